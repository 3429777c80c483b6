"""The installed Python module: imported from the prefix's dist-packages (not the build tree), it
reads the probe file the installed binary wrote.  python3 installed_python.py SITE_DIR PROBES.json"""
import sys

site, probes = sys.argv[1], sys.argv[2]
import probebake  # noqa: E402  (PYTHONPATH=SITE_DIR)

assert probebake.__file__.startswith(site), probebake.__file__
p = probebake.read_probes(probes)
assert p["stored"].shape[0] == 1 and p["stored"].shape[2] == 3, p["stored"].shape
print("installed python ok")
