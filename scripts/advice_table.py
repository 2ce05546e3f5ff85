"""Prints the advice check (issue 15 item 5, markdown) from
scripts/validate_models.sh's folder: on each held-out scenario's rendered
p-s landscape, for targets 30, 40, 50 and 60 dB and s = 1, 2, 4, 8, whether
the advisor's smallest p meets the target when rendered (its failure rate)
and how many bits it gives beyond the true smallest p (its waste), per
model kind, each with the margin validated for its kind
(models.VALIDATED_ERROR_DB)."""
import os
import sys

from precisiondvr import models as M

out = sys.argv[1]
mean = M.load_model(os.path.join(out, "mean-model.json"))
print("| scenario | model | margin (dB) | advised | fails | declined (a p reaches it) | failure rate | mean waste (bits) |")
print("|---|---|---|---|---|---|---|---|")
totals = {}
for name in sorted(n[:-3] for n in os.listdir(out) if n.endswith("-ps") and os.path.isdir(os.path.join(out, n))):
    vti = os.path.join(out, name + "-ps", "landscape.vti")
    instance_path = os.path.join(out, name + "-instance-ps.json")
    if not (os.path.exists(vti) and os.path.exists(instance_path)):
        continue
    for kind in ("instance", "hybrid", "mean"):
        path = os.path.join(out, "%s-%s-ps.json" % (name, kind))
        if kind == "mean":
            model = mean
            model.SetRayLength(M.load_model(instance_path).GetRayLength())
        elif os.path.exists(path):
            model = M.load_model(path)
        else:
            continue
        margin = M.VALIDATED_ERROR_DB[kind]
        cases, s = M.check_advice(model, vti, margin)
        t = totals.setdefault(kind, {"advised": 0, "fails": 0, "declined": 0, "waste": []})
        t["advised"] += s["advised"]
        t["fails"] += s["failures"]
        t["declined"] += s["declined"]
        t["waste"] += [c["waste_bits"] for c in cases if c["outcome"] == "meets"]
        print("| %s | %s | %.2f | %d | %d | %d | %.0f%% | %s |" % (
            name, kind, margin, s["advised"], s["failures"], s["declined"], 100 * s["failure_rate"],
            "-" if s["mean_waste_bits"] is None else "%.2f" % s["mean_waste_bits"]))
for kind, t in totals.items():
    rate = t["fails"] / t["advised"] if t["advised"] else 0.0
    waste = sum(t["waste"]) / len(t["waste"]) if t["waste"] else float("nan")
    print("| **all scenarios** | %s | %.2f | %d | %d | %d | %.0f%% | %.2f |" % (
        kind, M.VALIDATED_ERROR_DB[kind], t["advised"], t["fails"], t["declined"], 100 * rate, waste))
print("| target (issue 15) | | | | | | <= 5% | <= 0.5 |")
