member: {kind: plate, length: 1 m}
ends: {left: clamped, right: free}
