# A 2 kg block on a spring of 200 N/m, sliding on the floor with a friction coefficient of 0.3
# under its weight, 19.62 N (docs/integrators.md): F = mu*N = 5.886 N, so each half cycle it
# loses 2F/k = 58.86 mm of amplitude and it stops where the spring's pull is within F: |x| <= 29.43 mm.
name: Friction damper
masses: {m: 2}
springs: {k: {between: [ground, m], k: 200}}
dampers: {floor: {between: [ground, m], mu: 0.3, normal: 19.62 N}}
