name: s
rows: []
