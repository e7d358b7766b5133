#!/usr/bin/env bash
# Renders the README's pictures: every scheme on CThead and on the engine with ./tiger render, then the cuts, the
# editors and the viewer on an oriented head CT. Needs ../shared/datasets (CThead, vhf_head_ct) beside the checkout;
# writes docs/images/{schemes,clip,iso}/*.png, docs/images/editor-*.png and docs/images/viewer-oriented.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=docs/images/schemes
tfs=$(mktemp -d)
mkdir -p "$out"
./tiger presets --out "$tfs" > /dev/null
cthead=(--volume ../shared/datasets/cthead/slices/CThead.%d --raw 256 256 0 uint16 be 1 1 2 --slices 1 113)
engine=(--volume datasets/engine/engine_256x256x128_uint8.raw.gz --raw 256 256 128 uint8 le)
for mode in ftb btf mip aip minip; do
  tf=(); shade=()
  case $mode in ftb|btf) tf=(--tf "$tfs/narrow-band-at-high-values.png"); shade=(--shade) ;; esac
  ./tiger render "${cthead[@]}" --mode "$mode" "${tf[@]}" "${shade[@]}" --size 320 320 --azimuth 150 --elevation 10 --distance 2.4 \
    --out "$out/cthead-$mode.png" > /dev/null
  case $mode in ftb|btf) tf=(--tf "$tfs/industrial-ct.png") ;; esac
  ./tiger render "${engine[@]}" --mode "$mode" "${tf[@]}" "${shade[@]}" --size 320 320 --azimuth 40 --elevation 25 --distance 2.3 \
    --out "$out/engine-$mode.png" > /dev/null
  echo "rendered $mode"
done
clip=docs/images/clip
mkdir -p "$clip"
for cut in crop clip; do
  case $cut in
    crop) c=(--crop 0 1 0 1 0.35 1) ;;
    clip) c=(--clip 1 0 1 0 --clip 0 -1 0 0.2) ;;
  esac
  ./tiger render "${cthead[@]}" --mode ftb --tf "$tfs/narrow-band-at-high-values.png" --shade "${c[@]}" --size 320 320 \
    --azimuth 150 --elevation 10 --distance 2.4 --out "$clip/cthead-$cut.png" > /dev/null
  ./tiger render "${engine[@]}" --mode ftb --tf "$tfs/industrial-ct.png" --shade "${c[@]}" --size 320 320 \
    --azimuth 40 --elevation 25 --distance 2.3 --out "$clip/engine-$cut.png" > /dev/null
  echo "rendered $cut"
done
iso=docs/images/iso
mkdir -p "$iso"
for cut in whole clip; do
  ct=(); en=()
  # CThead cut by the plane through the centre facing the camera, the engine as in the cuts above
  [ $cut = clip ] && ct=(--clip 0.49 0.17 -0.85 0) && en=(--clip 1 0 1 0 --clip 0 -1 0 0.2)
  ./tiger render "${cthead[@]}" --mode iso --iso 0.22 0.95 0.75 0.6 0.3 --iso 0.5 1 1 0.92 1 --shade "${ct[@]}" \
    --size 320 320 --azimuth 150 --elevation 10 --distance 2.4 --out "$iso/cthead-$cut.png" > /dev/null
  ./tiger render "${engine[@]}" --mode iso --iso 0.3 0.45 0.6 0.9 0.3 --iso 0.7 1 0.85 0.6 1 --shade "${en[@]}" \
    --size 320 320 --azimuth 40 --elevation 25 --distance 2.3 --out "$iso/engine-$cut.png" > /dev/null
  echo "rendered iso $cut"
done

# the editors' pictures (docs/images/editor-1d.png, editor-2d.png): a Swing program, under Xvfb when there is no display
mvn -q -B test-compile
shots=$(mktemp -d)
cp="target/classes:target/test-classes:$(cat target/runtime.classpath)"
javac -d "$shots" -cp "$cp" docs/screenshots/tiger/ui/*.java
display=(); [ -n "${DISPLAY:-}" ] || display=(xvfb-run -a -s "-screen 0 1600x1000x24")
"${display[@]}" java -cp "$shots:$cp" tiger.ui.EditorScreenshots docs/images
echo "pictured the editors"
# the viewer on an oriented dataset (docs/images/viewer-oriented.png): patient directions, the cube, iso thumbs
"${display[@]}" java -cp "$shots:$cp" tiger.ui.ViewerScreenshots ../shared/datasets/vhf_head_ct/dicom docs/images
echo "pictured the oriented viewer"
