// SPDX-License-Identifier: MIT
// Pascal VOC XML (one <annotation> file per image), read and written element by element.
//
// Layout: <root>/Annotations/*.xml, <root>/JPEGImages/, <root>/ImageSets/Main/ with
// {train,val,trainval,test}.txt and <class>_<split>.txt (flags 1 / -1 / 0 = difficult
// only); a flat folder of XML files beside their images (labelImg) and a single XML file
// are read too. Files may have an <?xml?> declaration or not, a UTF-8 BOM, CRLF ends.
//
// Coordinates: <bndbox> integers are 1-based inclusive pixel indices by default
// (VocOffset::kOneBased: pixels xmin..xmax span [xmin - 1, xmax] in the pixel frame);
// VocOffset::kZeroBased reads them as continuous coordinates (labelme2voc, Datumaro).
// Decimals are accepted and written back as decimals.
//
// Kept: <filename> and <size> become the sample's image path and size; <truncated>,
// <difficult>, <occluded> the object's flags; graspkit's own <group_id>, <track_id>,
// <score>, <iscrowd> their fields; every other element (folder, path, source, owner,
// segmented, pose, part, actions, unknown ones) and XML attribute (roLabelImg's
// verified) is kept as an attribute (formats/xml_elements.h: ElementToJson) and written back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

// Which flavour of VOC-style XML is written: roLabelImg adds <type> to every object and
// writes rotated boxes as <robndbox>. Both are read by the same parser.
enum class XmlDialect { kVoc, kRoLabelImg };

// One annotation file, before class names become category ids.
struct ParsedXml {
  Sample sample;                         // objects in file order, category_id not yet set
  std::vector<std::string> class_names;  // the <name> of each object
  std::vector<int> object_numbers;       // each object's place among the <object>s, from 1
  std::vector<int> object_lines;         // the line of each <object>
  std::string filename;                  // text of <filename>
  int size_line = 0;                     // of <size>, for size errors
  std::vector<Error> skipped;            // lenient: bad objects left out

  // "annotation/object[3] (line 40)" for messages about object k.
  std::string ObjectWhere(size_t k) const;
};

// Whether ParseVocXml keeps the elements and XML attributes the model has no field for
// (as attributes, see above), or drops them (for callers that never look at them: lint).
enum class VocExtras { kKeep, kDrop };

// Parses one annotation file. Bad input fails naming `path` and the element (and line);
// with `lenient`, a bad object is left out and listed in `skipped` instead. Dropping the
// extras changes nothing else (not the objects, flags, errors or skips).
Result<ParsedXml> ParseVocXml(const std::string& bytes, const std::string& path, VocOffset offset,
                              bool lenient, VocExtras extras = VocExtras::kKeep);

// The annotation file of `sample`, whose objects hold only boxes (VOC) or boxes and
// rotated boxes (roLabelImg). `filename` is written as <filename>.
std::string FormatVocXml(const Sample& sample, const Dataset& dataset, const std::string& filename,
                         XmlDialect dialect, VocOffset offset, Report& report);

// Registry entry (formats/registry.h).
int DetectVoc(const std::filesystem::path& path);
Result<Dataset> ReadVoc(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::unique_ptr<SampleSource>> OpenVocSource(const std::filesystem::path& path, const ReadOptions& options,
                                                    Report& report);
Result<std::unique_ptr<SampleSink>> OpenVocSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                const WriteOptions& options);
Result<std::vector<ImagePlacement>> WriteVoc(const Dataset& dataset, const WriteTarget& target,
                                             const WriteOptions& options, Report& report);
Capabilities VocCapabilities();

}  // namespace graspkit::formats
