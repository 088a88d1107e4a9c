# install_missing PACKAGE...: installs the Debian packages not yet installed (as root, apt-get).
# generator DIR: the cmake generator flags for build directory DIR -- Ninja for a new one (it
# compiles a library's dependants while it links; make waits, target by target), none for an
# existing one (it keeps the generator it was configured with).
# Sourced by setup.sh, sanitize.sh, fuzz.sh and coverage.sh.
install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "cmdp needs these Debian packages; run as root or install them: ${missing[*]}" >&2
    exit 1
  fi
  echo "installing: ${missing[*]}"
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

generator() {
  [ -f "$1/CMakeCache.txt" ] || echo "-G Ninja"
}
