a: &x {b: *x}
- [
