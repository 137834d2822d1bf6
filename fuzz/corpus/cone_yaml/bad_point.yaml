cones_left:
- [1, a]
cones_right: []
