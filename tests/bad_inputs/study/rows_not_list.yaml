name: s
rows: {a: 1}
