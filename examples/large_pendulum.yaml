name: A pendulum released at 120° (large angle)
bodies:
  bob: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: true}   # the exact m·g·l·sin θ
gravity: 9.81
initial:
  displacement: {bob.rz: 2.0943951023931953}    # 120° in rad
