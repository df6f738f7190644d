model:
  dh:
    links:
      - {a: 0.5, mass: -2}
bounds: {lower: -1, upper: 1}
start: {q: [0]}
target: {q: [10]}
