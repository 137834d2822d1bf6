track:
  left:
  - {position: [0, 0], class: blue, ? [a]: 1}
