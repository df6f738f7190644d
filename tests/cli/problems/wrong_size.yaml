model:
  preset: pedro_two_link
start: {q: [0, 0]}
target: {q: [45, 60, 10]}
