# COCO reading speed: ground truth + results into Datasets vs load + parse (simdjson).
graspkit_add_executable(coco_read_bench SRCS coco_read_bench.cc LINK_LIBS graspkit_formats simdjson::simdjson)
# COCO -> DOTA conversion vs load + parse, and vs load + parse + writing the label bytes.
graspkit_add_executable(coco_to_dota_bench SRCS coco_to_dota_bench.cc LINK_LIBS graspkit_formats simdjson::simdjson)
# Conversion speed (run_convert_bench.sh): generated VOC and LabelMe label sets, and the
# read + parse floor the conversions are measured against.
graspkit_add_executable(make_label_sets SRCS make_label_sets.cc LINK_LIBS graspkit_formats fmt::fmt)
graspkit_add_executable(parse_floor SRCS parse_floor.cc LINK_LIBS graspkit_formats PkgConfig::TINYXML2 TBB::tbb nlohmann_json::nlohmann_json
                        simdjson::simdjson fmt::fmt)
