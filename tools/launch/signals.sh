# Sourced first by the launchers (pick_place.sh, hold.sh, replay.sh): makes Ctrl-C and `kill -INT`
# reach them when they were started in the background by a script (CI, a supervisor, nohup, `&`
# without job control). Such a shell inherits SIGINT and SIGQUIT ignored, bash cannot trap a signal
# ignored on entry, and every child would inherit the same - so the launcher re-execs itself once
# (same pid) with both at their defaults. perl is Essential in Debian.
# usage: . signals.sh "$0" "$@"   (before anything else runs)
if [ -z "${DAVIL_SIGNALS_RESET:-}" ]; then
  export DAVIL_SIGNALS_RESET=1
  exec perl -e '$SIG{INT} = "DEFAULT"; $SIG{QUIT} = "DEFAULT"; exec { $ARGV[0] } @ARGV or die "signals.sh: cannot exec $ARGV[0]: $!\n"' -- "$BASH" "$@"
fi
unset DAVIL_SIGNALS_RESET
