// SPDX-License-Identifier: MIT
// The folder layouts VOC and roLabelImg share (see formats/voc.h): finding annotation
// files and their images, ImageSets/Main split lists and per-class flag files, and
// writing the VOC layout with optional six-digit renaming.
#pragma once

#include <filesystem>
#include <vector>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"
#include "formats/voc.h"

namespace graspkit::formats {

// Detector score for the VOC-style layouts: files whose objects carry <type> or
// <robndbox> are roLabelImg; others plain VOC.
int DetectXmlDataset(const std::filesystem::path& path, XmlDialect dialect);

// Reads <root>/Annotations/*.xml (+ JPEGImages, ImageSets/Main), a flat folder of XML
// files, or one XML file. Annotation files are parsed in parallel; categories get ids in
// the order of the sorted file list.
Result<Dataset> ReadXmlDataset(const std::filesystem::path& path, const ReadOptions& options, Report& report);

// ReadXmlDataset one sample at a time (formats/sample_source.h): the files are scanned
// once (image paths, classes, splits), then each is parsed again when taken.
Result<std::unique_ptr<SampleSource>> OpenXmlSource(const std::filesystem::path& path, Format format,
                                                    const ReadOptions& options, Report& report);

// Assigns the samples (annotation stems `ids`) their splits from ImageSets/Main, else (a
// segmentation release) ImageSets/Segmentation: train, val, test before other lists,
// trainval last; per-class flag files are checked against the objects (counted).
Status ReadVocSplits(const std::filesystem::path& root, const std::vector<std::string>& ids, Dataset& dataset,
                     Report& report);

// A sink (formats/sample_sink.h) writing Annotations/<name>.xml, JPEGImages/<name><ext>
// (placements), ImageSets/Main lists when samples have splits, and for VOC the
// segmentation images (formats/voc_segmentation.h).
Result<std::unique_ptr<SampleSink>> OpenXmlSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                const WriteOptions& options, XmlDialect dialect);

}  // namespace graspkit::formats
