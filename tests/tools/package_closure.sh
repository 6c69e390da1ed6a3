#!/usr/bin/env bash
# The CTest entry `package_closure`: every path the configure found on this machine, and every
# header and library the build used, belongs to a Debian package in the dependency closure of
# tools/setup.sh's package list. A package missing from that list then fails here on any
# machine, not only on a fresh one where the configure or the build would stop.
#
#   package_closure.sh (--setup SETUP_SH | --packages FILE) [--ignore DIR]...
#                      [--build DIR]... [--cache FILE]... [--paths FILE]...
#
#   --setup SETUP_SH  the package list is `SETUP_SH --print-packages` (its mode follows CI and
#                     MORPHOX_SANITIZED_SUITE as setup.sh's does)
#   --packages FILE   the package list is FILE, one package a line (the fixture's)
#   --ignore DIR      paths under DIR (the source tree) are the project's own: not checked
#   --build DIR       --cache DIR/CMakeCache.txt --paths DIR/found_paths.txt --ignore DIR, and
#                     for a Ninja build the headers of its dependency log and the libraries
#                     its link steps name
#   --cache FILE      a CMakeCache.txt: the entries named *_LIBRARY*, *_LIBRARIES,
#                     *_INCLUDE_DIR(S), *_DIR and *_EXECUTABLE, the compilers and the build
#                     program. Not the binary tools CMake picks from whatever is installed
#                     (CMAKE_AR is llvm-ar-14 for clang where llvm-14 is installed, else
#                     binutils' ar): another machine finds another one, not nothing.
#   --paths FILE      lines ORIGIN=PATH[;PATH...] (found_paths.txt, cmake/found_paths.cmake)
#
# Each path is looked up with `dpkg-query -S` as written and as its merged-/usr twin (Debian 12
# links /bin, /lib, ... to /usr/bin, /usr/lib, ...; dpkg records the path a package ships);
# if no package owns it, along its symbolic links (/usr/bin/c++ -> /etc/alternatives/c++ ->
# /usr/bin/g++) and as its real path. A path passes when one of its owners (a directory can
# have several) is in the closure: `apt-cache depends --recurse` of the list, with every
# alternative of a `|` dependency and every provider of a virtual package. That reads the
# installed packages' records when `apt-get update` never ran. It fails when its owners are
# all outside the closure, or when no package owns it (installed by hand). Paths that do not
# exist on this machine are not checked. Exit 0 when all pass, 1 otherwise, 2 on bad usage.
set -euo pipefail

log() { echo "package_closure: $*"; }
usage() {
  echo "usage: package_closure.sh (--setup SETUP_SH | --packages FILE) [--ignore DIR]..." \
    "[--build DIR]... [--cache FILE]... [--paths FILE]..." >&2
  exit 2
}

setup=
package_file=
ignored=()
builds=()
caches=()
path_files=()
while (($#)); do
  (($# >= 2)) || usage
  case $1 in
    --setup) setup=$2 ;;
    --packages) package_file=$2 ;;
    --ignore) ignored+=("$2") ;;
    --build) builds+=("$2") ;;
    --cache) caches+=("$2") ;;
    --paths) path_files+=("$2") ;;
    *) usage ;;
  esac
  shift 2
done
[[ -n $setup || -n $package_file ]] || usage
for build in "${builds[@]}"; do
  caches+=("$build/CMakeCache.txt")
  path_files+=("$build/found_paths.txt")
  ignored+=("$build")
done

# --- The package list and its closure (one apt-cache call).
if [[ -n $setup ]]; then
  list=$("$setup" --print-packages)
  list_name="$setup --print-packages"
else
  list=$(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$package_file")
  list_name=$package_file
fi
read -r -d '' -a packages <<<"$list" || true
((${#packages[@]})) || { log "no packages in $list_name"; exit 2; }
# The closure: the unindented lines of the output, each a package reached (<virtual> ones too,
# their providers on lines of their own); perl:any is perl.
closure=$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
  --no-replaces --no-enhances "${packages[@]}")
declare -A in_closure=()
mapfile -t names < <(sed -n 's/^<\?\([^ <>:][^ <>:]*\).*/\1/p' <<<"$closure")
for name in "${names[@]}"; do
  in_closure[$name]=1
done
for p in "${packages[@]}"; do
  [[ -n ${in_closure[$p]:-} ]] || log "note: apt knows no package $p (not installed, no package lists)"
done

# --- The paths, each with where it came from.
declare -A origin=()
order=()
add_path() { # PATH ORIGIN
  local path=$1
  [[ $path == /* && $path != *-NOTFOUND ]] || return 0
  if [[ -z ${origin[$path]:-} ]]; then
    origin[$path]=$2
    order+=("$path")
  fi
}
add_list() { # VALUE ORIGIN: a CMake list
  local item items
  IFS=';' read -r -a items <<<"$1"
  for item in "${items[@]}"; do
    add_path "$item" "$2"
  done
}

entry_pattern='^([A-Za-z0-9_.+-]+):([A-Z]+)=(.*)$'
name_pattern='_(LIBRARY|LIBRARY_[A-Z]+|LIBRARIES|INCLUDE_DIR|INCLUDE_DIRS|DIR|EXECUTABLE)$'
name_pattern+='|^CMAKE_[A-Z]+_COMPILER$|^CMAKE_MAKE_PROGRAM$'
for cache in "${caches[@]}"; do
  [[ -f $cache ]] || { log "no $cache"; exit 2; }
  while IFS= read -r line; do
    [[ $line =~ $entry_pattern ]] || continue
    name=${BASH_REMATCH[1]} type=${BASH_REMATCH[2]} value=${BASH_REMATCH[3]}
    # STATIC entries are the project's own folders (morphox_BINARY_DIR).
    [[ $type != STATIC && $type != INTERNAL ]] || continue
    if [[ $name =~ $name_pattern ]]; then
      add_list "$value" "$name in $cache"
    fi
  done <"$cache"
done
for file in "${path_files[@]}"; do
  [[ -f $file ]] || { log "no $file (configure the build again)"; exit 2; }
  while IFS= read -r line; do
    [[ $line == *=* ]] && add_list "${line#*=}" "${line%%=*} in $file"
  done <"$file"
done
for build in "${builds[@]}"; do
  generator=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build/CMakeCache.txt")
  [[ $generator == Ninja && -f $build/build.ninja ]] || continue
  ninja=$(sed -n 's/^CMAKE_MAKE_PROGRAM:FILEPATH=//p' "$build/CMakeCache.txt")
  # mapfile, not `while read`: read takes a pipe one byte at a time.
  mapfile -t headers < <("${ninja:-ninja}" -C "$build" -t deps | sed -n 's/^ \+\(\/.*\)/\1/p' |
    sort -u)
  for header in "${headers[@]}"; do
    add_path "$header" "a header the build of $build included"
  done
  mapfile -t libraries < <(sed -n 's/^ *LINK_LIBRARIES = //p' "$build/build.ninja" | tr ' ' '\n' |
    grep '^/' | sort -u)
  for library in "${libraries[@]}"; do
    add_path "$library" "a library a link step of $build names"
  done
done

# Normalised (compilers may report /usr/bin/../lib/...), then the project's own and the
# missing ones left out.
((${#order[@]})) || { log "no paths to check"; exit 2; }
mapfile -t normal < <(realpath --no-symlinks --canonicalize-missing -- "${order[@]}")
ignored_prefixes=()
for dir in "${ignored[@]}"; do
  ignored_prefixes+=("$(realpath --no-symlinks --canonicalize-missing -- "$dir")/"
                     "$(realpath --canonicalize-missing -- "$dir")/")
done
declare -A from=() seen=()
checked=()
missing=0
for i in "${!order[@]}"; do
  path=${normal[$i]}
  [[ -z ${seen[$path]:-} ]] || continue
  seen[$path]=1
  for prefix in "${ignored_prefixes[@]}"; do
    [[ $path/ != "$prefix"* ]] || continue 2
  done
  if [[ ! -e $path ]]; then
    missing=$((missing + 1))
    continue
  fi
  from[$path]=${origin[${order[$i]}]}
  checked+=("$path")
done
((${#checked[@]})) || { log "no paths to check"; exit 2; }

# --- Owners, from one dpkg-query call per round (no subshell per path: thousands of headers).
declare -A owners=()
lookup() { # PATH...: owners[PATH] = "pkg pkg ..." for the paths dpkg knows
  local line lines path names name
  mapfile -t lines < <(dpkg-query -S -- "$@" 2>/dev/null || true)
  for line in "${lines[@]}"; do
    [[ $line != "diversion by "* && $line == *": /"* ]] || continue
    path=/${line#*: /}
    names=${line%%: /*}
    owners[$path]=
    for name in ${names//,/ }; do
      owners[$path]+="${name%%:*} "
    done
  done
}
declare -A candidates=() # PATH -> the paths to look up for it, in order, one a line
queries=()
add_candidate() { # PATH CANDIDATE: CANDIDATE and its merged-/usr twin
  local twin=$2
  case $2 in
    /usr/bin/* | /usr/sbin/* | /usr/lib/* | /usr/lib32/* | /usr/lib64/* | /usr/libx32/*)
      twin=${2#/usr} ;;
    /bin/* | /sbin/* | /lib/* | /lib32/* | /lib64/* | /libx32/*) twin=/usr$2 ;;
  esac
  candidates[$1]+="$2"$'\n'
  queries+=("$2")
  if [[ $twin != "$2" ]]; then
    candidates[$1]+="$twin"$'\n'
    queries+=("$twin")
  fi
}
declare -A owner_of=() # PATH -> the owners of its first candidate dpkg knows
resolve() { # PATH...
  local path candidate
  for path in "$@"; do
    while IFS= read -r -d $'\n' candidate; do
      if [[ -n $candidate && -n ${owners[$candidate]+set} ]]; then
        owner_of[$path]=${owners[$candidate]}
        break
      fi
    done <<<"${candidates[$path]}"
  done
}
for path in "${checked[@]}"; do
  add_candidate "$path" "$path"
done
lookup "${queries[@]}"
unowned=()
for path in "${checked[@]}"; do
  [[ -n ${owners[$path]+set} ]] || unowned+=("$path")
done
resolve "${unowned[@]}"
# Paths no package owns as written: their links, one step at a time, then their real path.
queries=()
second=()
for path in "${unowned[@]}"; do
  [[ -z ${owner_of[$path]:-} ]] || continue
  second+=("$path")
  link=$path
  for _ in {1..20}; do
    [[ -L $link ]] || break
    target=$(readlink -- "$link")
    [[ $target == /* ]] || target=$(dirname -- "$link")/$target
    link=$(realpath --no-symlinks --canonicalize-missing -- "$target")
    add_candidate "$path" "$link"
  done
  add_candidate "$path" "$(realpath -- "$path")"
done
if ((${#second[@]})); then
  lookup "${queries[@]}"
  resolve "${second[@]}"
fi

# --- The verdict.
failures=0
declare -A used=()
for path in "${checked[@]}"; do
  names=${owners[$path]:-${owner_of[$path]:-}}
  if [[ -z $names ]]; then
    log "$path (${from[$path]}): in no Debian package (installed by hand?)"
    failures=$((failures + 1))
    continue
  fi
  inside=
  for name in $names; do
    if [[ -n ${in_closure[$name]:-} ]]; then
      inside=$name
      break
    fi
  done
  if [[ -n $inside ]]; then
    # A folder several packages share (/usr/include) names no package of its own.
    [[ ${names% } != *" "* ]] || inside="(shared folders)"
    used[$inside]=$((${used[$inside]:-0} + 1))
  else
    names=${names% }
    log "$path (${from[$path]}): in ${names// /, }, outside the dependency closure of $list_name"
    failures=$((failures + 1))
  fi
done
summary="${#checked[@]} paths checked ($missing absent here), against the ${#in_closure[@]}"
summary+=" packages in the dependency closure of the ${#packages[@]} of $list_name"
if ((failures)); then
  log "FAILED: $failures of $summary"
  exit 1
fi
log "all $summary; their packages: $(for p in "${!used[@]}"; do echo "$p(${used[$p]})"; done |
  sort | tr '\n' ' ')"
