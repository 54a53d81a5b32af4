"""Is a delayed joint servo stable? A one-joint model of the physiological person's actuation.

  python3 studies/delayed_servo_stability.py

One segment of inertia I about its joint (and, for the trunk, gravity's toppling stiffness),
driven as model/physiological_actuation.h drives a coordinate: a share ak of the stiffness kp and ad
of the damping kd act at once; the rest, on the joint state a reflex delay (30 ms) old, excites a
first-order activation (15 ms rising, 60 ms falling), updated every 2 ms control interval and
integrated at 0.5 ms. No strength bound: an unstable loop grows without limit here. Starting 0.05
rad off, it prints the largest |q| over the last of 4 simulated seconds for the default gains
(controllers/pd_gains.cpp) scaled by 1, 1/2, 1/4 and 1/8: below 0.05 the loop settles, far above
it diverges. This is the study behind model/README.md, "Why half the stiffness acts at once".
"""
import math

SEGMENTS = [  # name, I [kg m^2], kp [N m/rad], kd [N m s/rad], gravity stiffness [N m/rad]
    ("trunk on both hips", 5.0, 1700, 100, 300),
    ("upper trunk on the lumbar joint", 3.0, 1700, 60, 200),
    ("shank on the knee", 0.5, 850, 50, 0),
    ("swinging foot, dorsiflexion", 0.012, 680, 10, 0),
    ("swinging foot, inversion", 0.0026, 300, 2, 0),
]


def settle(I, kp, kd, ak, ad, delay=0.030, tau_on=0.015, tau_off=0.060, gravity=0.0,
           control=0.002, dt=0.0005, seconds=4.0):
    n = int(round(delay / control))
    q, u = 0.05, 0.0
    history = [(q, u)] * (n + 1)
    a = e = None
    tau = tau_on
    worst = 0.0
    per_control = int(round(control / dt))
    for i in range(int(seconds / dt)):
        if i % per_control == 0:
            history.append((q, u))
            history.pop(0)
            qd, ud = history[0]
            e = -((1 - ak) * kp * qd + (1 - ad) * kd * ud)
            if a is None:
                a = e
            tau = tau_on if abs(e) > abs(a) else tau_off
        a = e + (a - e) * math.exp(-dt / tau)
        u += dt * (-ak * kp * q - ad * kd * u + a + gravity * q) / I
        q += dt * u
        if i * dt > seconds - 1:
            worst = max(worst, abs(q))
    return worst


def main():
    for ak, ad in [(0.3, 0.3), (0.3, 1.0), (0.5, 1.0)]:
        print(f"intrinsic stiffness fraction {ak}, damping fraction {ad}: max |q| [rad] in the last second")
        for name, I, kp, kd, g in SEGMENTS:
            cells = [f"x{s:g}: {settle(I, kp * s, kd * s, ak, ad, gravity=g):.2g}" for s in (1, 0.5, 0.25, 0.125)]
            print(f"  {name:<34} " + "  ".join(cells))


if __name__ == "__main__":
    main()
