#!/usr/bin/env bash
exec "$(dirname "$0")/link.sh" x86_64-w64-mingw32-gcc "$@"
