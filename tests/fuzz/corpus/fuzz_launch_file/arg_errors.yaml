args: {needed: , other: "1"}
processes:
  - name: x
    executable: $(var other)$(env HOME)
    set: {a: $(var missing)}
#arg undeclared=1
