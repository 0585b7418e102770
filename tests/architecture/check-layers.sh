#!/bin/bash
# The dependency picture of the tree: folders as boxes in layers, includes as
# arrows. Every arrow must run down: a folder's code (include/, src/, apps/, its
# own bench/; not tests/, which may use anything above what they test) includes
# only folders of lower layers. Prints the arrows that run up or sideways and
# fails; writes the picture as SVG when given a file (docs/dependencies.svg).
#
#   tests/architecture/check-layers.sh [--svg FILE]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
svg=
[[ ${1:-} == --svg ]] && svg=${2:?--svg FILE}

# The layers, lowest first; a folder is libs/<name> (its headers gpgstack/<name>/)
# or services/<name> (services/common's headers are gpgstack/service/).
layers=(
  "names"
  "config solver messages plots"
  "game"
  "planning learning conversions"
  "scenario car sharing records transport"
  "simulation"
  "services/common"
  "services/planner services/perception_replay services/learner services/telemetry"
)
declare -A layer_of
for i in "${!layers[@]}"; do for f in ${layers[$i]}; do layer_of[$f]=$i; done; done

folder_of_header() {  # gpgstack/<x>/ → folder
  [[ $1 == service ]] && echo services/common || echo "$1"
}

bad=0
declare -A arrows
for folder in "${!layer_of[@]}"; do
  dir=$root/libs/$folder
  [[ $folder == services/* ]] && dir=$root/$folder
  [[ -d $dir ]] || { echo "check-layers: no folder $dir" >&2; exit 2; }
  while IFS= read -r target; do
    to=$(folder_of_header "$target")
    [[ $to == "$folder" ]] && continue
    [[ -n ${layer_of[$to]:-} ]] || { echo "check-layers: $folder includes gpgstack/$target/, in no layer" >&2; bad=1; continue; }
    arrows["$folder>$to"]=1
    if (( layer_of[$to] >= layer_of[$folder] )); then
      echo "check-layers: $folder (layer ${layer_of[$folder]}) includes $to (layer ${layer_of[$to]}):" >&2
      grep -rln --include='*.cpp' --include='*.hpp' "#include \"gpgstack/$target/" "$dir" |
        grep -v '/tests/' | sed "s|^$root/|  |" >&2
      bad=1
    fi
  done < <(find "$dir" \( -name tests -o -name test_support \) -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print |
             xargs grep -ohE '#include "gpgstack/[a-z_]+/' | sed -E 's|#include "gpgstack/([a-z_]+)/|\1|' | sort -u)
done

if [[ -n $svg ]]; then
  # Boxes: one row per layer, the lowest at the bottom; arrows from box to box.
  w=176 h=28 gap=20 rowgap=56 top=30
  declare -A cx cy
  rows=${#layers[@]}
  width=0
  for i in "${!layers[@]}"; do
    n=$(wc -w <<<"${layers[$i]}"); (( n * (w + gap) > width )) && width=$(( n * (w + gap) ))
  done
  width=$(( width + gap ))
  height=$(( top + rows * (h + rowgap) ))
  {
    printf '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">\n' "$width" "$height"
    printf '<defs><marker id="a" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="6" markerHeight="6" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#888"/></marker></defs>\n'
    printf '<text x="%d" y="18" font-size="14">gpgstack: folders by layer, includes as arrows (every arrow runs down)</text>\n' "$gap"
    for i in "${!layers[@]}"; do
      row=$(( rows - 1 - i )); x=$gap
      for f in ${layers[$i]}; do
        y=$(( top + row * (h + rowgap) + rowgap / 2 ))
        cx[$f]=$(( x + w / 2 )); cy[$f]=$y
        x=$(( x + w + gap ))
      done
    done
    for a in "${!arrows[@]}"; do
      from=${a%>*} to=${a#*>}
      printf '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="#888" stroke-width="1" marker-end="url(#a)"/>\n' \
        "${cx[$from]}" "$(( cy[$from] + h ))" "${cx[$to]}" "${cy[$to]}"
    done
    for f in "${!cx[@]}"; do
      printf '<rect x="%d" y="%d" width="%d" height="%d" rx="4" fill="#eef3fb" stroke="#3b6db3"/>\n' \
        "$(( cx[$f] - w / 2 ))" "${cy[$f]}" "$w" "$h"
      printf '<text x="%d" y="%d" text-anchor="middle">%s</text>\n' "${cx[$f]}" "$(( cy[$f] + 18 ))" "$f"
    done
    printf '</svg>\n'
  } >"$svg"
  # What was drawn: a box and a label per folder, an arrow per include.
  boxes=$(grep -c '<rect' "$svg") lines=$(grep -c '<line' "$svg")
  if (( boxes != ${#layer_of[@]} || lines != ${#arrows[@]} )); then
    echo "check-layers: $svg has $boxes boxes and $lines arrows, not ${#layer_of[@]} and ${#arrows[@]}" >&2
    bad=1
  fi
  for f in "${!layer_of[@]}"; do grep -q ">$f</text>" "$svg" || { echo "check-layers: no box $f" >&2; bad=1; }; done
  echo "check-layers: wrote $svg (${#arrows[@]} arrows)"
fi
[[ $bad == 0 ]] && echo "check-layers: every include of the ${#layer_of[@]} folders runs to a lower layer"
exit $bad
