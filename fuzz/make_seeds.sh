#!/usr/bin/env bash
# Seed corpora for the fuzz targets (fuzz/*_fuzz.cc), from samples/, ../shared/data and a
# few lines written here for the text formats: every input is a choice byte (which
# variant of the reader, fuzz/fuzz_input.h) and a real file.
#   fuzz/make_seeds.sh DIR    ->  DIR/<target>/...
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
shared=../shared/data
n=0
# seed TARGET CHOICE FILE...: one input per file, its bytes after the choice byte.
seed() {
  local target=$1 choice=$2
  shift 2
  mkdir -p "$out/$target"
  local f
  for f in "$@"; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    { printf "\\x$(printf %02x "$choice")"; head -c 262144 "$f"; } > "$out/$target/seed-$n"
  done
}
# text TARGET CHOICE TEXT: one input from text written here.
text() {
  mkdir -p "$out/$1"
  n=$((n + 1))
  { printf "\\x$(printf %02x "$2")"; printf '%s' "$3"; } > "$out/$1/seed-$n"
}
shopt -s nullglob globstar

for c in 0 1 2 4; do seed voc_xml $c samples/tabletop/rolabelimg/Annotations/*.xml "$shared"/rolabelimg/*.xml \
  "$shared"/labelme/bbox_detection/data_dataset_voc/Annotations/*.xml; done
for c in 0 1; do seed labelme $c samples/tabletop/labelme/*.json "$shared"/labelme/*/data_annotated/*.json; done
for c in 0 1; do seed coco $c "$shared"/labelme/*/data_dataset_coco/annotations.json tests/python/data/small_gt.json; done
for c in 2 3; do seed coco $c tests/python/data/small_bbox_results.json tests/python/data/small_segm_results.json; done
text coco 0 '{"images":[{"id":1,"file_name":"a.jpg","width":4,"height":3}],"categories":[{"id":1,"name":"cup"}],"annotations":[{"id":1,"image_id":1,"category_id":1,"bbox":[0,0,2,2],"area":4,"iscrowd":1,"segmentation":{"size":[3,4],"counts":"04"}}]}'
text coco 2 '[{"image_id":7,"category_id":3,"score":0.5,"keypoints":[1,1,1,2,2,1]},{"image_id":1,"category_id":1,"score":0.9,"segmentation":{"size":[48,64],"counts":[10,5,20]}}]'

for c in 0 8; do seed text_labels $c "$shared"/dota/labelTxt/*.txt; done
text text_labels 1 $'0 0.5 0.5 0.2 0.3\n2 0.1 0.1 0.05 0.05 0.9\n'
text text_labels 2 $'1 0.1 0.1 0.5 0.1 0.5 0.6 0.1 0.6\n'
text text_labels 3 $'0 0.1 0.1 0.6 0.1 0.6 0.7 0.1 0.7\n'
text text_labels 4 $'253.0 319.7\n309.4 307.9\n328.5 380.5\n275.1 392.4\nNaN NaN\nNaN NaN\nNaN NaN\nNaN NaN\n'
text text_labels 5 $'512.3;480.0;-30.5;60.0;22.0\n100;100;0;10;5\n'
text text_labels 6 $'img_001.png cup 10 20 110 220 bowl 5 5 50 50\n'
text mot_text 0 $'1,1,10,20,30,40,1,1,1\n2,1,12,21,30,40,1,1,1\n2,2,50,50,10,10,1,1,1\n'
text mot_text 1 $'1,-1,10,20,30,40,0.9,-1,-1,-1\n1,-1,11,20,30,40,0.8,-1,-1,-1\n'
seed mot_text 0 tests/motion/data/*.txt

for f in samples/**/*.yaml; do
  case $f in
    *sorting_paper*|*fetch_thesis*) seed augment_yaml 0 "$f" ;;
    *composite*) seed augment_yaml 1 "$f" ;;
    *videos*) seed augment_yaml 3 "$f" ;;
    *sequences*) seed augment_yaml 2 "$f" ;;
    *scenes*) seed depth_yaml 0 "$f" ;;
    *rules*) seed depth_yaml 1 "$f" ;;
    *arm*) seed depth_yaml 2 "$f" ;;
  esac
done

seed image_header 0 samples/tabletop/images/tabletop_01.jpg "$shared"/dota/images/* \
  "$shared"/labelme/instance_segmentation/data_dataset_voc/SegmentationClass/* "$shared"/opencv-chessboard/*
for f in "$out"/image_header/*; do truncate -s '<4096' "$f"; done  # a header is in the first bytes
echo "$n seeds in $out" >&2
