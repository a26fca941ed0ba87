platform: {}
---
scene: {}
