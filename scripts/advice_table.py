"""Prints the advice check (issue 15 item 5, markdown) from
scripts/validate_models.sh's folder: on each held-out scenario's rendered
p-s landscape, for targets 30, 40, 50 and 60 dB and s = 1, 2, 4, 8, whether
the advisor's smallest p meets the target when rendered (its failure rate)
and how many bits it gives beyond the true smallest p (its waste), per
model form and kind, each with the margin validated for its form and kind
(models.validated_error_db)."""
import os
import sys

from precisiondvr import models as M

out = sys.argv[1]
scenes = []  # (kind, model, landscape) of every row, for the margin sweep
print("| scenario | model | margin (dB) | advised | fails | declined (a p reaches it) | failure rate | mean waste (bits) |")
print("|---|---|---|---|---|---|---|---|")
totals = {}
for name in sorted(n[:-3] for n in os.listdir(out) if n.endswith("-ps") and os.path.isdir(os.path.join(out, n))):
    vti = os.path.join(out, name + "-ps", "landscape.vti")
    instance_path = os.path.join(out, name + "-instance-ps.json")
    if not (os.path.exists(vti) and os.path.exists(instance_path)):
        continue
    kinds = [(f, k) for f in ("paper", "octave") for k in ("instance", "hybrid", "mean")]
    # With validate_models.sh --descriptors: the descriptor mean model and
    # the hybrid with its V.
    kinds += [("octave", "descriptor"), ("octave", "dhybrid")]
    for form, kind in kinds:
        prefix = "" if form == "paper" else "-octave"
        path = os.path.join(out, "%s%s-%s-ps.json" % (name, prefix, kind))
        if kind == "mean":
            # The mean model at this scenario's ray length l (a copy each).
            model = M.load_model(os.path.join(out, "mean-model.json" if form == "paper" else "mean-model-octave.json"))
            model.SetRayLength(M.load_model(instance_path).GetRayLength())
        elif os.path.exists(path):
            model = M.load_model(path)
        else:
            continue
        label = "%s %s" % (form, kind)
        margin = M.validated_error_db(model)
        landscape = M.read_landscape(vti)
        scenes.append((label, model, landscape))
        cases, s = M.check_advice(model, landscape, margin)
        t = totals.setdefault(label, {"advised": 0, "fails": 0, "declined": 0, "waste": [], "margin": margin})
        t["advised"] += s["advised"]
        t["fails"] += s["failures"]
        t["declined"] += s["declined"]
        t["waste"] += [c["waste_bits"] for c in cases if c["outcome"] == "meets"]
        print("| %s | %s | %.2f | %d | %d | %d | %.0f%% | %s |" % (
            name, label, margin, s["advised"], s["failures"], s["declined"], 100 * s["failure_rate"],
            "-" if s["mean_waste_bits"] is None else "%.2f" % s["mean_waste_bits"]))
for kind, t in totals.items():
    rate = t["fails"] / t["advised"] if t["advised"] else 0.0
    waste = sum(t["waste"]) / len(t["waste"]) if t["waste"] else float("nan")
    print("| **all scenarios** | %s | %.2f | %d | %d | %d | %.0f%% | %.2f |" % (
        kind, t["margin"], t["advised"], t["fails"], t["declined"], 100 * rate, waste))
print("| target (issue 15) | | | | | | <= 5% | <= 0.5 |")

# The margin each kind would need: the smallest (0 to 20 dB, 0.25 dB steps)
# at which at most 5% of the advised cases over these scenarios fail, with
# the waste and declines it costs. A margin chosen here is a validation
# figure: it holds for scenes like these, not a fit on them.
print()
print("| model | margin for <= 5% failures (dB) | advised | fails | declined | mean waste (bits) |")
print("|---|---|---|---|---|---|")
for kind in totals:
    rows = [(m, l) for k, m, l in scenes if k == kind]
    if not rows:
        continue
    found = None
    for step in range(0, 81):
        margin = 0.25 * step
        advised = fails = declined = 0
        waste = []
        for m, l in rows:
            cases, s = M.check_advice(m, l, margin)
            advised += s["advised"]
            fails += s["failures"]
            declined += s["declined"]
            waste += [c["waste_bits"] for c in cases if c["outcome"] == "meets"]
        if advised and fails <= 0.05 * advised:
            found = (margin, advised, fails, declined, sum(waste) / len(waste) if waste else float("nan"))
            break
    if found:
        print("| %s | %.2f | %d | %d | %d | %.2f |" % ((kind,) + found))
    else:
        print("| %s | none up to 20 dB | | | | |" % kind)
