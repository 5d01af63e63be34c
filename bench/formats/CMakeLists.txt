# COCO reading speed: ground truth + results into Datasets vs load + parse (simdjson).
graspkit_add_executable(coco_read_bench SRCS coco_read_bench.cc LINK_LIBS graspkit_formats simdjson::simdjson)
# COCO -> DOTA conversion vs load + parse, and vs load + parse + writing the label bytes.
graspkit_add_executable(coco_to_dota_bench SRCS coco_to_dota_bench.cc LINK_LIBS graspkit_formats simdjson::simdjson)
