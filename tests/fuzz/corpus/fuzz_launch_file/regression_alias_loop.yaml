processes:
  - name: &x [*x]
    executable: a
    set: &y {a: *y}
