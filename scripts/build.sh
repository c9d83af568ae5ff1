#!/usr/bin/env bash
# Configures and builds rotoraero in build/ (Release). Extra arguments go to cmake.
# Then makes the Python package of the build tree (build/python/rotoraero) importable by
# Debian's /usr/bin/python3 through a .pth file in that user's site-packages, so that
# `/usr/bin/python3 -c "import rotoraero"` works after the set-up: a .pth rather than
# `cmake --install`, since it needs no root and always imports the current build (an
# installed copy goes stale at the next build). `cmake --install build` installs it
# for good (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)"
if compgen -G "build/python/rotoraero/_core*.so" >/dev/null; then
  /usr/bin/python3 - "$PWD/build/python" <<'PY'
import pathlib, site, sys
if not site.ENABLE_USER_SITE:
    sys.exit(f"build.sh: user site-packages disabled: set PYTHONPATH={sys.argv[1]} "
             "or run cmake --install build")
d = pathlib.Path(site.getusersitepackages())
d.mkdir(parents=True, exist_ok=True)
(d / "rotoraero.pth").write_text(sys.argv[1] + "\n")
PY
fi
