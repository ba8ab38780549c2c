robot: {start: [1.0, 1.0, 0]}
---
robot: {start: [2.0, 1.0, 0]}
