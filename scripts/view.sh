#!/usr/bin/env bash
# Serves a run's replay viewer (docs/viewer.md) on 127.0.0.1 and prints its address; Ctrl-C
# stops it. The page also works opened straight from the file system (RUN_DIR/replay/index.html);
# this is for browsers or set-ups that block local files.
#   scripts/view.sh RUN_DIR [PORT]     PORT: 0 or none picks a free one
set -euo pipefail
run=${1:?usage: scripts/view.sh RUN_DIR [PORT]}
port=${2:-0}
dir=$run/replay
[ -f "$dir/index.html" ] || { echo "error: '$dir/index.html' not found: run the program with --replay" >&2; exit 2; }
command -v python3 >/dev/null || { echo "error: python3 not found" >&2; exit 1; }
exec python3 - "$dir" "$port" <<'PY'
import functools, http.server, sys
folder, port = sys.argv[1], int(sys.argv[2])
handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=folder)
handler.log_message = lambda *args: None
with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as server:
    print(f"view: http://127.0.0.1:{server.server_address[1]}/index.html (Ctrl-C stops)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
PY
