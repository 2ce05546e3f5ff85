"""How well can the paper's p-s model (eqs. 5-6) fit a rendered landscape at
all? For each NAME-ps-converged landscape in a folder (scripts/reproduce.sh
or validate_models.sh output), prints the mean |model - rendered| of
  - the model built from the landscape's own extracted features, and
  - the best robust least-squares fit of the seven p-s parameters to all
    of its points (scipy), the floor no instance model can go below.

  pvpython scripts/model_floor.py FOLDER [FOLDER...]
"""
import json
import os
import sys

import numpy as np
import scipy.optimize as so

from precisiondvr import landscape as L
from precisiondvr import models as M
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

KEYS = ("k_k2", "k_m2", "m_k2", "m_m2", "k3", "k4", "m3")
print("| landscape | from its features | least-squares floor |")
print("|---|---|---|")
for folder in sys.argv[1:]:
    for name in sorted(os.listdir(folder)):
        d = os.path.join(folder, name)
        if not (name.endswith("-ps-converged") or name.endswith("-ps")) or not os.path.isdir(d):
            continue
        with open(os.path.join(d, "features.json")) as f:
            features = json.load(f)
        if not (features.get("VI") or {}).get("valid"):
            continue
        l = features.get("ray_length") or 40.0
        model = M.new_model(M.parameters_from_features(None, features))
        model.SetRayLength(l)
        vti = os.path.join(d, "landscape.vti")
        own = M.validate(model, vti, "ps")["mean_db"]
        r = vtkXMLImageDataReader()
        r.SetFileName(vti)
        r.Update()
        snr = L.grid(r.GetOutput())
        p, s, _ = L.axes(r.GetOutput())
        P, S = np.meshgrid(p, s)
        ok = np.isfinite(snr)

        def predict(x):
            kk2, km2, mk2, mm2, k3, k4, m3 = x
            return np.maximum(0, np.minimum(k3 * S * S + k4 * S + m3, (kk2 * S * l + km2) * P + mk2 * S * l + mm2))
        fit = so.least_squares(lambda x: (predict(x) - snr)[ok], [model.GetParameter(k) for k in KEYS], loss="soft_l1")
        floor = np.abs(predict(fit.x) - snr)[ok].mean()
        print("| %s | %.2f dB | %.2f dB |" % (name, own, floor))
sys.stdout.flush()
os._exit(0)
