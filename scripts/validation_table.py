"""Prints our Table 4 (markdown) from scripts/validate_models.sh's folder."""
import json
import os
import sys

from precisiondvr import models as M

out = sys.argv[1]
PAPER = {  # READING-NOTES Table 4: mean / std / images
    "ps instance": "1.12-1.77 dB / 0.86-2.32 / 23-28", "ps hybrid": "1.73-5.88 dB / 2.21-4.72 / 9",
    "ps mean": "30.8-43.1 dB / 15.7-21.5", "pq instance": "1.31-3.76 dB / 1.42-2.72 / 11-20",
    "pq mean": "1.85-19.2 dB / 1.93-8.64"}


mean = M.load_model(os.path.join(out, "mean-model.json"))
print("| scenario | p-s instance: mean / std (images) | p-s hybrid: mean / std (images) | p-s mean model | "
      "p-q instance: mean / std (images) | p-q mean model |")
print("|---|---|---|---|---|---|")
totals = {}
for name in sorted(n[:-3] for n in os.listdir(out) if n.endswith("-ps") and os.path.isdir(os.path.join(out, n))):
    ps_vti = os.path.join(out, name + "-ps", "landscape.vti")
    pq_vti = os.path.join(out, name + "-pq", "landscape.vti")
    cells = []
    for kind, path, vti in (("ps", "instance-ps", ps_vti), ("ps", "hybrid-ps", ps_vti), ("ps", None, ps_vti),
                            ("pq", "instance-pq", pq_vti), ("pq", None, pq_vti)):
        if not os.path.exists(vti) or (path and not os.path.exists(os.path.join(out, "%s-%s.json" % (name, path)))):
            cells.append("- (8-bit data: no p-q)")
            continue
        model = M.load_model(os.path.join(out, "%s-%s.json" % (name, path))) if path else mean
        if not path:
            # The mean model at this scenario's ray length l.
            model.SetRayLength(M.load_model(os.path.join(out, name + "-instance-ps.json")).GetRayLength())
        v = M.validate(model, vti, kind)
        label = "%s %s" % (kind, path.split("-")[0] if path else "mean")
        totals.setdefault(label, []).append(v["mean_db"])
        images = (" (%d)" % model.GetImagesUsed()) if path else ""
        cells.append("%.2f / %.2f%s" % (v["mean_db"], v["std_db"], images))
    print("| %s | %s |" % (name, " | ".join(cells)))
print("| **mean over scenarios** | %s |" % " | ".join(
    "%.2f" % (sum(totals[k]) / len(totals[k])) for k in ("ps instance", "ps hybrid", "ps mean", "pq instance",
                                                          "pq mean")))
print("| paper (Table 4) | %s |" % " | ".join(PAPER[k] for k in ("ps instance", "ps hybrid", "ps mean", "pq instance",
                                                                "pq mean")))
