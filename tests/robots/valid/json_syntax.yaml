{"name": "json_robot", "convention": "modified", "angle_unit": "rad", "length_unit": "m",
 "links": [{"joint": "revolute", "a": 0.25, "alpha": -1.5, "d": 0.125, "offset": 0.5, "limits": [-1, 2]},
           {"joint": "prismatic", "theta": 0.75, "offset": -0.25, "limits": [0, 0.5]}],
 "tool": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]]}
