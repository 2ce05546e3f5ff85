"""Prints our Table 4 (markdown) from scripts/validate_models.sh's folder:
one table per model form (the paper's, then the octave form), and the two
forms side by side with the paper's own Table 4."""
import json
import os
import sys

from precisiondvr import models as M

out = sys.argv[1]
PAPER = {  # READING-NOTES Table 4: mean / std / images
    "ps instance": "1.12-1.77 dB / 0.86-2.32 / 23-28", "ps hybrid": "1.73-5.88 dB / 2.21-4.72 / 9",
    "ps mean": "30.8-43.1 dB / 15.7-21.5", "pq instance": "1.31-3.76 dB / 1.42-2.72 / 11-20",
    "pq mean": "1.85-19.2 dB / 1.93-8.64"}


KINDS = ("ps instance", "ps hybrid", "ps mean", "pq instance", "pq mean")


def table(form):
    """One form's Table 4; returns the mean over scenarios per column and
    the images each instance fit used."""
    prefix = "" if form == "paper" else "-octave"
    mean_path = os.path.join(out, "mean-model.json" if form == "paper" else "mean-model-octave.json")
    print("### %s form\n" % form)
    print("| scenario | p-s instance: mean / std (images) | p-s hybrid: mean / std (images) | p-s mean model | "
          "p-q instance: mean / std (images) | p-q mean model |")
    print("|---|---|---|---|---|---|")
    totals, images = {}, {}
    for name in sorted(n[:-3] for n in os.listdir(out) if n.endswith("-ps") and os.path.isdir(os.path.join(out, n))):
        ps_vti = os.path.join(out, name + "-ps", "landscape.vti")
        pq_vti = os.path.join(out, name + "-pq", "landscape.vti")
        cells = []
        for kind, path, vti in (("ps", "instance-ps", ps_vti), ("ps", "hybrid-ps", ps_vti), ("ps", None, ps_vti),
                                ("pq", "instance-pq", pq_vti), ("pq", None, pq_vti)):
            file = os.path.join(out, "%s%s-%s.json" % (name, prefix, path)) if path else None
            if not os.path.exists(vti) or (file and not os.path.exists(file)):
                cells.append("- (8-bit data: no p-q)")
                continue
            if file:
                model = M.load_model(file)
            else:
                # The mean model at this scenario's ray length l.
                model = M.load_model(mean_path)
                model.SetRayLength(M.load_model(os.path.join(out, name + "-instance-ps.json")).GetRayLength())
            v = M.validate(model, vti, kind)
            label = "%s %s" % (kind, path.split("-")[0] if path else "mean")
            totals.setdefault(label, []).append(v["mean_db"])
            if file:
                images.setdefault(label, []).append(model.GetImagesUsed())
            cells.append("%.2f / %.2f%s" % (v["mean_db"], v["std_db"], (" (%d)" % model.GetImagesUsed()) if file else ""))
        print("| %s | %s |" % (name, " | ".join(cells)))
    means = {k: sum(totals[k]) / len(totals[k]) for k in KINDS if totals.get(k)}
    print("| **mean over scenarios** | %s |" % " | ".join("%.2f" % means[k] if k in means else "-" for k in KINDS))
    print("| paper (Table 4) | %s |\n" % " | ".join(PAPER[k] for k in KINDS))
    return means, images


results = {form: table(form) for form in ("paper", "octave")}


def descriptor_table():
    """The octave mean model of each scene from its descriptors, and the
    hybrid model with that V (validate_models.sh --descriptors)."""
    names = sorted(n[:-3] for n in os.listdir(out) if n.endswith("-ps") and os.path.isdir(os.path.join(out, n)))
    if not any(os.path.exists(os.path.join(out, n + "-octave-descriptor-ps.json")) for n in names):
        return {}
    print("### octave form, V and VI from the scene's descriptors\n")
    print("| scenario | p-s descriptor mean model | p-s hybrid, V from the descriptors (images) | p-q descriptor mean model |")
    print("|---|---|---|---|")
    totals = {}
    for name in names:
        cells = []
        for label, suffix, kind, vti in (("ps descriptor", "descriptor-ps", "ps", name + "-ps"),
                                         ("ps dhybrid", "dhybrid-ps", "ps", name + "-ps"),
                                         ("pq descriptor", "descriptor-ps", "pq", name + "-pq")):
            file = os.path.join(out, "%s-octave-%s.json" % (name, suffix))
            vti = os.path.join(out, vti, "landscape.vti")
            if not (os.path.exists(file) and os.path.exists(vti)):
                cells.append("-")
                continue
            model = M.load_model(file)
            v = M.validate(model, vti, kind)
            totals.setdefault(label, []).append(v["mean_db"])
            cells.append("%.2f / %.2f%s" % (v["mean_db"], v["std_db"],
                                           " (%d)" % model.GetImagesUsed() if "hybrid" in label else ""))
        print("| %s | %s |" % (name, " | ".join(cells)))
    means = {k: sum(v) / len(v) for k, v in totals.items()}
    print("| **mean over scenarios** | %s |\n" % " | ".join(
        "%.2f" % means[k] if k in means else "-" for k in ("ps descriptor", "ps dhybrid", "pq descriptor")))
    return means


descriptor_means = descriptor_table()
print("### the two forms side by side (mean over scenarios; images per instance fit)\n")
print("| model | paper's form, ours | octave form | the paper (Table 4) |")
print("|---|---|---|---|")
for k in KINDS:
    cells = []
    for form in ("paper", "octave"):
        means, images = results[form]
        n = images.get(k)
        cells.append(("%.2f dB" % means[k] if k in means else "-") + (" (%d-%d images)" % (min(n), max(n)) if n else ""))
    extra = {"ps hybrid": "ps dhybrid", "ps mean": "ps descriptor", "pq mean": "pq descriptor"}.get(k)
    if extra in descriptor_means:
        cells[1] += "; from descriptors %.2f dB" % descriptor_means[extra]
    print("| %s | %s | %s | %s |" % (k.replace("ps", "p-s").replace("pq", "p-q"), cells[0], cells[1], PAPER[k]))
