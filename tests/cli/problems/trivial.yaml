# The target equals the start: the answer is T = 0 without solving anything.
model:
  preset: pedro_two_link
start: {q: [30, 40]}
target: {q: [30, 40]}
