cables: 5
