model:
  preset: pedro_two_link
bounds: {lower: [-12, 12], upper: [12, 12]}
start: {q: [0, 0]}
target: {q: [45, 60]}
