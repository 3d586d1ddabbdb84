# Only what is required: every other key takes its documented default.
name: one_joint
links:
  - joint: revolute
