track:
  left:
    - position: [22.00, 0.00, 0]
      class: blue
    - position: [19.05, 11.00, 0]
      class: blue
    - position: [11.00, 19.05, 0]
      class: blue
    - position: [0.00, 22.00, 0]
      class: blue
    - position: [-11.00, 19.05, 0]
      class: blue
    - position: [-19.05, 11.00, 0]
      class: blue
    - position: [-22.00, 0.00, 0]
      class: blue
    - position: [-19.05, -11.00, 0]
      class: blue
    - position: [-11.00, -19.05, 0]
      class: blue
    - position: [-0.00, -22.00, 0]
      class: blue
    - position: [11.00, -19.05, 0]
      class: blue
    - position: [19.05, -11.00, 0]
      class: blue
  right:
    - position: [18.00, 0.00, 0]
      class: yellow
    - position: [15.59, 9.00, 0]
      class: yellow
    - position: [9.00, 15.59, 0]
      class: yellow
    - position: [0.00, 18.00, 0]
      class: yellow
    - position: [-9.00, 15.59, 0]
      class: yellow
    - position: [-15.59, 9.00, 0]
      class: yellow
    - position: [-18.00, 0.00, 0]
      class: yellow
    - position: [-15.59, -9.00, 0]
      class: yellow
    - position: [-9.00, -15.59, 0]
      class: yellow
    - position: [-0.00, -18.00, 0]
      class: yellow
    - position: [9.00, -15.59, 0]
      class: yellow
    - position: [15.59, -9.00, 0]
      class: yellow
  time_keeping:
    - {position: [20, -0.5, 0], class: big_orange}
