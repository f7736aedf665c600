#!/usr/bin/env bash
# A drop on a cylinder: config/scenes/cylinder.yaml (a solid circle of
# radius 0.2, the relax60 drop's area as the exact 90-degree drop on its top) relaxing to
# theta_D = 60, 90 and 120 against the exact shape (Analysis exactCylinderCap): bench/solid_drop.sh.
#   bash bench/cylinder.sh [JOBS] [DX]
set -euo pipefail
SCENE=config/scenes/cylinder.yaml ANGLES=${ANGLES:-60 90 120} exec bash "$(dirname "$0")/solid_drop.sh" "$@"
