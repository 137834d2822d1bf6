cones_left: []
cones_left: []
