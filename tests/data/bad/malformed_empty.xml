<!-- expect: the scene holds no element -->
