#!/usr/bin/env bash
# Runs a command inside a new network namespace with only a multicast-capable loopback, so LCM's UDP
# multicast never leaves it (docs/lcm-channels.md). Needs root (or unprivileged user namespaces).
set -euo pipefail
exec unshare -n -- bash -c 'ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && exec "$@"' netns "$@"
