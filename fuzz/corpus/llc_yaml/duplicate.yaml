full: {}
full: {}
