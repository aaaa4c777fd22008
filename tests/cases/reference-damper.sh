# Sourced by the erdamp cases, . "$CASES/reference-damper.sh" (run.sh
# sets CASES): the plates and the fluid of the dissertation's large ER
# damper (PHYSICS.md section 3: plates 4.76 mm thick, 0.356 m long,
# 0.254 m wide, inner gaps 0.78 mm, eta = 0.01 Pa s) as erdamp options.
# Each case adds the plate count, the outer gap and the yield stress or
# field law it needs, and writes the options out in full where it leaves
# one of these out.
DAMPER='--thick 4.76e-3 --l 0.356 --b 0.254 --hi 0.78e-3 --eta 0.01'
