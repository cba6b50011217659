#!/usr/bin/env bash
# pip's way in (docs/python.md): a venv that sees the system's numpy, pip install
# --no-build-isolation --no-index of a copy of the package's sources (setup.py, pyproject.toml,
# python/playful) taking the module from this build (PLAYFUL_CMAKE_BUILD, so that the library is
# not compiled again), then the installed package imported from outside the tree, an experiment
# stepped and a program run.
#   pip_install.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR PYTHON
set -euo pipefail
build=$1 source=$2 scratch=$3 python=$4
"$python" -c "import ensurepip, venv" 2>/dev/null || { echo "SKIP: no venv/ensurepip (python3-venv)"; exit 77; }
rm -rf "$scratch"
mkdir -p "$scratch/src/docs" "$scratch/src/python"
cp "$source/setup.py" "$source/pyproject.toml" "$scratch/src/"
cp "$source/docs/python.md" "$scratch/src/docs/"
cp -r "$source/python/playful" "$scratch/src/python/"
"$python" -m venv --system-site-packages "$scratch/venv"
PLAYFUL_CMAKE_BUILD="$build" "$scratch/venv/bin/pip" install --no-build-isolation --no-index \
  --quiet "$scratch/src"
cd "$scratch"
"$scratch/venv/bin/python" - "$scratch/venv" <<'PY'
import sys
import playful
assert playful.__file__.startswith(sys.argv[1]), playful.__file__
e = playful.Experiment("crawler", seed=1).step(100)
assert e.sensors.shape == (2,) and e.steps == 100
s = playful.run("crawler", simtime="2s", out="run", plots=False)
assert s["status"] == "ok", s
print(f"pip_install: playful {playful.__version__} installed in the venv, stepped and ran")
PY
