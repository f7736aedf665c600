#!/usr/bin/env bash
# The background pressure the studies' BACKGROUND=scaled uses at N particles per 0.5:
# max(100, 1.5 alpha / h) with alpha = 1 and h = dx = 0.5 / N (bench/RESULTS.md, the rod).
#   bash bench/scaled_background.sh N
/usr/bin/python3 -c "print(max(100.0, 1.5 * 1.0 / (0.5 / $1)))"
