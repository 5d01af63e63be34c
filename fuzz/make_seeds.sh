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

calib=samples/calib/eye-in-hand-charuco
seed calib_files 0 $calib/camera.yaml "$shared"/handeye-charuco/cal_data.yaml
seed calib_files 3 $calib/poses/0.yaml $calib/poses/1.yaml "$shared"/handeye-charuco/poses/1.yaml
seed calib_files 9 $calib/truth.yaml
seed calib_files 11 $calib/corners.json
text calib_files 1 $'<?xml version="1.0"?>\n<opencv_storage>\n<camera_matrix type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt><data>500. 0. 320. 0. 500. 240. 0. 0. 1.</data></camera_matrix>\n<distortion_coefficients type_id="opencv-matrix"><rows>1</rows><cols>5</cols><dt>d</dt><data>0. 0. 0. 0. 0.</data></distortion_coefficients></opencv_storage>\n'
text calib_files 2 '{"camera_matrix": {"type_id": "opencv-matrix", "rows": 3, "cols": 3, "dt": "d", "data": [500, 0, 320, 0, 500, 240, 0, 0, 1]}, "distortion_coefficients": {"type_id": "opencv-matrix", "rows": 1, "cols": 5, "dt": "d", "data": [0, 0, 0, 0, 0]}}'
text calib_files 4 $'name,x,y,z,qx,qy,qz,qw\na.png,0.1,0.2,0.3,0,0,0,1\nb.png,0.1,0.25,0.3,0,0,0.7071068,0.7071068\n'
text calib_files 20 $'0,100,200,300,1,0,0,0\n1,110,200,300,0.7071068,0,0.7071068,0\n'
text calib_files 5 '{"poses": [{"name": "a", "position": [0.1, 0.2, 0.3], "quaternion": [0, 0, 0, 1]}, {"x": 1, "y": 2, "z": 3, "qx": 0, "qy": 0, "qz": 0, "qw": 1}]}'
text calib_files 6 $'name, x, y, z\np1, 0.1, 0.2, 0.3\n# a comment\np2, 0.4, 0.5, 0.6\n'
text calib_files 7 '{"points": [[0.1, 0.2, 0.3], {"name": "q", "x": 1, "y": 2, "z": 3}]}'
text calib_files 8 $'- [0.1, 0.2, 0.3]\n- {name: q, x: 1, y: 2, z: 3}\n'
text calib_files 10 '{"transformation": {"x": 0.1, "y": 0, "z": 0.5, "qx": 0, "qy": 0, "qz": 0, "qw": 1}}'
text file_readers 0 $'path: .\ntrain: images/train\nval: images/val\nnames:\n  0: cup\n  1: box\nnc: 2\n'
text file_readers 0 $'train: [a, b]\nnames: [cup, box]\ndownload: https://example.com/x.zip\n'
seed file_readers 1 "$shared"/labelme/instance_segmentation/data_dataset_voc/SegmentationClass/* \
  "$shared"/labelme/instance_segmentation/data_dataset_voc/SegmentationObject/*
text file_readers 2 $'P0001 0.9 10 10 50 10 50 40 10 40\nP0002 0.5 1.5 2.5 100 2 100 80 1 80\n'
text file_readers 6 $'P0001 0.9 10 10 50 10 50 40\nP0003 0.5 1 2 3 4 5 6 7 8\n'

seed image_header 0 samples/tabletop/images/tabletop_01.jpg "$shared"/dota/images/* \
  "$shared"/labelme/instance_segmentation/data_dataset_voc/SegmentationClass/* "$shared"/opencv-chessboard/*
for f in "$out"/image_header/*; do truncate -s '<4096' "$f"; done  # a header is in the first bytes
echo "$n seeds in $out" >&2
