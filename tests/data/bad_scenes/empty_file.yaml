# expect: 1 the scene file is empty
