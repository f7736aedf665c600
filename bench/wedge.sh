#!/usr/bin/env bash
# A drop in a 60-degree wedge: config/scenes/wedge.yaml (the relax60 drop's
# area as the exact 90-degree drop in the notch) relaxing to theta_D = 30 (a concave meniscus),
# 60 (straight), 90 and 120 against the exact shape (Analysis exactWedgeCap): bench/solid_drop.sh.
#   bash bench/wedge.sh [JOBS] [DX]
set -euo pipefail
SCENE=config/scenes/wedge.yaml ANGLES=${ANGLES:-30 60 90 120} exec bash "$(dirname "$0")/solid_drop.sh" "$@"
