member: 3
ends: {left: fixed, right: free}
