#!/usr/bin/env bash
exec "$(dirname "$0")/link.sh" aarch64-linux-gnu-gcc "$@"
