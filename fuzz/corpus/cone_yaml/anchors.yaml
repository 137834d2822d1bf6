cones_left: &l
- [0, 0]
- [5, 0]
- [5, 5]
cones_right: *l
