name: x
gains: {kp: [1, 2}
