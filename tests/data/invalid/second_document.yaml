# error: $FILE:4:1: a second YAML document (after '---' or '...'): a file holds one document
robot:
  start: [1.0, 1.0, 0]
---
robot:
  start: [2.0, 1.0, 0]
