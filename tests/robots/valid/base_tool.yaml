# A base of Rz(90 deg) moved to (1, 2, 3); a tool of Rx(45 deg) written to 7 digits (accepted:
# within 1e-6 of orthonormal) with a last row off by 1e-10 (accepted: within 1e-9).
name: mounted
links:
  - {joint: revolute, a: 0.3}
base:
  - [0, -1, 0, 1]
  - [1,  0, 0, 2]
  - [0,  0, 1, 3]
  - [0,  0, 0, 1]
tool:
  - [1, 0,          0,         0]
  - [0, 0.7071068, -0.7071068, 0]
  - [0, 0.7071068,  0.7071068, 0.05]
  - [1e-10, 0,      0,         1]
