#!/usr/bin/env bash
# Installs what tests/peer/peer.py needs: Mitsuba 3.9.1 from PyPI (with its
# Dr.Jit) and the LLVM 19 library its llvm_ad_rgb backend loads at run time
# (Debian's libllvm19). Run as root, or with sudo for the apt-get line.
set -euo pipefail
if ! ldconfig -p | grep -q 'libLLVM.so.19\|libLLVM-19'; then
    apt-get update -q
    apt-get install -y -q libllvm19
fi
python3 -m pip install -q mitsuba==3.9.1
python3 -c "import mitsuba; mitsuba.set_variant('llvm_ad_rgb'); print('mitsuba', mitsuba.__version__, 'llvm_ad_rgb ok')"
