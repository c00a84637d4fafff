#!/bin/sh
# Stands for flexgraph in tests/tools/test_sofa_compatibility.py: it runs the
# real program ($FLEXGRAPH_REAL) except on the scenes named for a fault:
# `check` of crash_at_check.scn dies of SIGSEGV, `run` of hang_at_run.scn never ends.
case "$*" in
check*crash_at_check.scn*) kill -SEGV $$ ;;
run*hang_at_run.scn*) exec sleep 600 ;;
esac
exec "$FLEXGRAPH_REAL" "$@"
