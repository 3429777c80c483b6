#!/bin/sh
# Serves a bake to the viewer on this machine and prints the address to open:
#   examples/viewer/serve.sh NAME.json [--chain CHAIN.ktx2] [--mode scene|chain] [--port N] [--query 'k=v&...']
# NAME.json is a probe file from `probebake probes --ktx2` (its textures beside it) or with an
# adaptive set (`probes --adaptive`, its NAME.bin beside it); the glTF is
# the one its settings.scene names. --chain adds a roughness chain (from `prefilter` or `capture
# --prefilter`) for metallic surfaces, or, with --mode chain, shows it on spheres. The server
# (Python's http.server, on 127.0.0.1; --port 0 picks a free one) serves only a folder of links
# to what the page reads: the viewer, the GLSL (runtime/shaders), three.js (examples/viewer/
# node_modules after `npm install` there, or the copy .ci/deps puts in build/texcheck; $THREE_DIR
# overrides), the bake's folder, the scene's folder and the chain's folder. Ctrl-C (or SIGTERM)
# stops it and removes the folder of links.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source=$(cd "$here/../.." && pwd)
probes="" chain="" mode=scene port=8000 query=""
while [ $# -gt 0 ]; do
  case $1 in
    --chain) chain=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --query) query=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "serve.sh: unknown option '$1'" >&2; exit 2 ;;
    *) [ -z "$probes" ] || { echo "serve.sh: one probe file, not '$1' too" >&2; exit 2; }; probes=$1; shift ;;
  esac
done
[ -n "$probes" ] || [ "$mode" = chain ] || { echo "usage: serve.sh NAME.json [--chain CHAIN.ktx2] [--mode scene|chain] [--port N]" >&2; exit 2; }
three=${THREE_DIR:-}
for t in "$here/node_modules/three" "$source/build/texcheck/node_modules/three"; do
  [ -n "$three" ] || [ ! -f "$t/build/three.module.js" ] || three=$t
done
[ -n "$three" ] || { echo "serve.sh: three.js not found: run 'npm install' in $here (or sh .ci/deps), or set THREE_DIR" >&2; exit 1; }
exec python3 - "$here" "$source/runtime/shaders" "$three" "$probes" "$chain" "$mode" "$port" "$query" <<'PY'
import functools, http.server, json, os, signal, sys, tempfile, urllib.parse
viewer, shaders, three, probes, chain, mode, port, query = sys.argv[1:]
root = tempfile.mkdtemp(prefix="probebake-view-")
links = {"viewer": viewer, "shaders": shaders, "three": three}
args = {"mode": mode}
def fail(message):
    print(f"serve.sh: {message}", file=sys.stderr)
    sys.exit(1)
if probes:
    try:
        with open(probes, encoding="utf-8") as f:
            description = json.load(f)
        scene = description["settings"]["scene"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"cannot read '{probes}': {e if isinstance(e, (OSError, ValueError)) else 'no settings.scene'}")
    if not description.get("textures") and not any(s.get("kind") == "adaptive" for s in description.get("sets", [])):
        fail(f"'{probes}' has no --ktx2 textures and no adaptive set: bake it with probes --ktx2 (or --adaptive)")
    if not os.path.isabs(scene) and not os.path.exists(scene):
        scene = os.path.join(os.path.dirname(os.path.abspath(probes)), scene)
    if not os.path.isfile(scene):
        fail(f"the scene '{scene}' that '{probes}' names is not there")
    links["bake"] = os.path.dirname(os.path.abspath(probes))
    links["scene"] = os.path.dirname(os.path.abspath(scene))
    args["probes"] = "/bake/" + os.path.basename(probes)
    args["scene"] = "/scene/" + os.path.basename(scene)
if chain:
    if not os.path.isfile(chain):
        fail(f"cannot read '{chain}': no such file")
    links["chain"] = os.path.dirname(os.path.abspath(chain))
    args["chain"] = "/chain/" + os.path.basename(chain)
for name, target in links.items():
    os.symlink(target, os.path.join(root, name))
def stop(signum, frame):  # SIGINT (even where a background job ignores it), SIGTERM, SIGHUP: clean up
    raise KeyboardInterrupt
for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
    signal.signal(s, stop)
class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".js": "text/javascript", ".glsl": "text/plain"}
    def log_message(self, *a):
        pass
server = http.server.ThreadingHTTPServer(("127.0.0.1", int(port)), functools.partial(Handler, directory=root))
address = f"http://127.0.0.1:{server.server_address[1]}/viewer/index.html?" + urllib.parse.urlencode(args, safe="/")
print(address + ("&" + query if query else ""), flush=True)
try:
    server.serve_forever()
except KeyboardInterrupt:
    pass
finally:
    for name in links:
        os.unlink(os.path.join(root, name))
    os.rmdir(root)
PY
