# Sourced by the launch scripts. require_local_url URL WHO: the URL must be udpm:// with exactly
# one query parameter ttl whose value is exactly 0 (TTL 0 never leaves this host). Parsed, not
# pattern-matched: ttl=05, ttl=0x1, ttl=1&ttl=0 and a missing ttl are refused.
require_local_url() {
  local url="$1" who="$2" query ttls=() p
  case "$url" in udpm://*) ;; *) echo "$who: the LCM URL must be udpm://…?ttl=0, not '$url'" >&2; exit 2 ;; esac
  query="${url#*\?}"
  [ "$query" != "$url" ] || query=""
  local IFS='&'
  for p in $query; do
    case "$p" in ttl=*) ttls+=("${p#ttl=}") ;; esac
  done
  if [ "${#ttls[@]}" -ne 1 ] || [ "${ttls[0]}" != 0 ]; then
    echo "$who: the LCM URL must carry exactly one ttl=0 (traffic stays on this host), not '$url'" >&2
    exit 2
  fi
}
