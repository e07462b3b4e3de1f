#!/usr/bin/env python3
"""policy_cells.py N ATOMS: N policies over ATOMS atoms and 50 actions for a before/after timing of
`pdbt check` (bench/README.md): a zone atom and a sensor atom per policy, obligation or prohibition
fixed per (zone, action) cell, 0.5% of the policies planted with the opposite modality."""
import random
import sys

random.seed(1)
n=int(sys.argv[1]); atoms=int(sys.argv[2]); actions=50
zones=atoms//10
out=["atoms { "+", ".join(f"s{i}" for i in range(atoms))+" }",
     "actions { "+", ".join(f"x{i}" for i in range(actions))+" }",
     "levels { l0 < l1 < l2 < l3 }"]
for p in range(n):
    z=random.randrange(zones); x=random.randrange(actions)
    mod="O" if (z*31+x)%2==0 else "F"
    if random.random()<0.005: mod = "F" if mod=="O" else "O"   # planted clash
    cond=f"s{z} & s{zones+random.randrange(atoms-zones)}"
    out.append(f"policy p{p} at l{random.randrange(4)}: {cond} -> {mod} x{x};")
print("\n".join(out))
