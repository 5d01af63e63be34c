// SPDX-License-Identifier: MIT
#include "motion/track_io.h"

#include <algorithm>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "formats/coco.h"
#include "formats/text_numbers.h"

namespace graspkit::motion {
namespace {

namespace fs = std::filesystem;

// seqinfo.ini's [Sequence] keys (name, imDir, frameRate, seqLength, imWidth, imHeight, imExt).
std::map<std::string, std::string> ReadSeqInfo(const fs::path& folder) {
  std::map<std::string, std::string> keys;
  std::ifstream in(folder / "seqinfo.ini");
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    keys[std::string(formats::Trim(line.substr(0, eq)))] = std::string(formats::Trim(line.substr(eq + 1)));
  }
  return keys;
}

const char* SequenceFile(MotRole role) { return role == MotRole::kTruth ? "gt/gt.txt" : "det/det.txt"; }

bool IsSequenceFolder(const fs::path& folder, MotRole role) {
  return fs::is_regular_file(folder / SequenceFile(role));
}

Result<TrackSequence> ReadSequenceFolder(const fs::path& folder, MotRole role) {
  const fs::path file = folder / SequenceFile(role);
  auto sequence = ReadMot(file, role);
  if (!sequence) return Fail(sequence.error());
  sequence->name = folder.filename().string();
  const auto info = ReadSeqInfo(folder);
  if (auto it = info.find("seqLength"); it != info.end()) {
    auto length = formats::ParseInteger(it->second, (folder / "seqinfo.ini").string(), "seqLength");
    if (!length) return Fail(length.error());
    if (*length < sequence->frames)
      return Fail(fmt::format("{} names frame {}, beyond seqLength {} of seqinfo.ini", file.string(), sequence->frames,
                              *length));
    sequence->frames = static_cast<int>(*length);
    sequence->Index();
  }
  // MOTChallenge names the frames imDir/000001.jpg (imExt).
  const auto dir = info.find("imDir");
  const auto ext = info.find("imExt");
  const fs::path images = folder / (dir != info.end() ? dir->second : "img1");
  if (fs::is_directory(images))
    for (int f = 1; f <= sequence->frames; ++f)
      sequence->frame_images.push_back((images / fmt::format("{:06d}{}", f, ext != info.end() ? ext->second : ".jpg")).string());
  return sequence;
}

std::string NameOfFile(const fs::path& file) {
  // SEQ/gt/gt.txt and SEQ/det/det.txt are named SEQ.
  const std::string stem = file.stem().string();
  const fs::path parent = file.parent_path();
  if ((stem == "gt" || stem == "det") && parent.filename() == stem && !parent.parent_path().empty())
    return parent.parent_path().filename().string();
  return stem;
}

// The centroid trackers measure from, when the region has an area.
Point CentroidOf(const AreaMoments& m) { return m.area > 0 ? Point{m.cx, m.cy} : Point{NAN, NAN}; }

Result<TrackSequence> FromDataset(const Dataset& dataset, MotRole role, const std::string& path) {
  TrackSequence sequence;
  sequence.name = fs::path(path).stem().string();
  sequence.frames = static_cast<int>(dataset.samples.size());
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& sample = dataset.samples[i];
    sequence.frame_images.push_back((dataset.root / sample.image_path).string());
    for (size_t k = 0; k < sample.objects.size(); ++k) {
      const Object& object = sample.objects[k];
      TrackBox row;
      row.frame = static_cast<int>(i) + 1;
      row.source = static_cast<int>(k);
      row.box = BoundingBox(object.geometry);
      row.score = object.score.value_or(1);
      row.category = object.category_id;
      if (object.track_id) row.id = *object.track_id;
      else if (role == MotRole::kTruth)
        return Fail(fmt::format("object {} of image '{}' has no track_id: truth objects need one", k, sample.image_path),
                    path);
      if (const auto* rotated = std::get_if<RotatedBox>(&object.geometry)) row.angle_rad = rotated->angle_rad;
      if (const auto* mask = std::get_if<Mask>(&object.geometry)) row.centroid = CentroidOf(MaskMoments(*mask));
      if (const auto* polygon = std::get_if<Polygon>(&object.geometry)) row.centroid = CentroidOf(PolygonMoments(*polygon));
      sequence.rows.push_back(row);
    }
  }
  sequence.Index();
  return sequence;
}

}  // namespace

Result<TrackSet> ReadTracks(const fs::path& path, MotRole role, const formats::ReadOptions& options, Report& report) {
  TrackSet set;
  if (!fs::exists(path)) return Fail("no such file or folder", path.string());
  if (!options.format && fs::is_regular_file(path) && LowerExtension(path) == ".txt") {
    auto sequence = ReadMot(path, role);
    if (!sequence) return Fail(sequence.error());
    sequence->name = NameOfFile(path);
    set.sequences.push_back(std::move(*sequence));
    return set;
  }
  if (!options.format && fs::is_directory(path)) {
    if (IsSequenceFolder(path, role)) {
      auto sequence = ReadSequenceFolder(path, role);
      if (!sequence) return Fail(sequence.error());
      set.sequences.push_back(std::move(*sequence));
      return set;
    }
    std::vector<fs::path> folders, files;
    const fs::path listed = fs::is_directory(path / "data") ? path / "data" : path;
    for (const auto& entry : fs::directory_iterator(listed)) {
      if (entry.is_directory() && IsSequenceFolder(entry.path(), role)) folders.push_back(entry.path());
      else if (entry.is_regular_file() && LowerExtension(entry.path()) == ".txt") files.push_back(entry.path());
    }
    if (!folders.empty() || !files.empty()) {
      std::sort(folders.begin(), folders.end());
      std::sort(files.begin(), files.end());
      for (const fs::path& folder : folders) {
        auto sequence = ReadSequenceFolder(folder, role);
        if (!sequence) return Fail(sequence.error());
        set.sequences.push_back(std::move(*sequence));
      }
      if (folders.empty())
        for (const fs::path& file : files) {
          auto sequence = ReadMot(file, role);
          if (!sequence) return Fail(sequence.error());
          set.sequences.push_back(std::move(*sequence));
        }
      return set;
    }
  }
  auto dataset = formats::Read(path, options, report);
  if (!dataset) return Fail(dataset.error());
  auto sequence = FromDataset(*dataset, role, path.string());
  if (!sequence) return Fail(sequence.error());
  set.sequences.push_back(std::move(*sequence));
  set.dataset = std::move(*dataset);
  return set;
}

Result<TrackSet> ReadCocoResultTracks(const fs::path& results, const fs::path& frames, const formats::ReadOptions& options,
                                      Report& report) {
  GRASPKIT_TRY(const Dataset images, formats::Read(frames, options, report));
  GRASPKIT_TRY(Dataset detections, formats::ReadCocoResults(results, images, options, report));
  GRASPKIT_TRY(TrackSequence sequence, FromDataset(detections, MotRole::kResults, results.string()));
  TrackSet set;
  set.sequences.push_back(std::move(sequence));
  set.dataset = std::move(detections);
  return set;
}

namespace {

// A dataset of boxes for a MOT input written as another format.
Dataset DatasetOfBoxes(const TrackSequence& sequence) {
  Dataset dataset;
  dataset.AddCategory("object");
  for (int f = 1; f <= sequence.frames; ++f) {
    Sample sample;
    sample.image_path = fmt::format("{}/img1/{:06d}.jpg", sequence.name, f);
    dataset.samples.push_back(std::move(sample));
  }
  return dataset;
}

Status WriteMotFiles(const std::vector<TrackSequence>& tracks, const fs::path& out, Overwrite overwrite) {
  auto output = AtomicOutput::Create(out, overwrite);
  if (!output) return Fail(output.error());
  if (tracks.size() == 1 && LowerExtension(out) == ".txt") {
    if (auto ok = WriteFile(output->staging(), FormatMot(tracks[0])); !ok) return ok;
  } else {
    if (auto ok = output->MakeDirectory(); !ok) return ok;
    for (const TrackSequence& sequence : tracks)
      if (auto ok = WriteFile(output->staging() / (sequence.name + ".txt"), FormatMot(sequence)); !ok) return ok;
  }
  return output->Commit();
}

}  // namespace

Status WriteTracks(const TrackSet& set, const std::vector<TrackSequence>& tracks, const fs::path& out,
                   const std::string& format, Overwrite overwrite, Report& report) {
  if (format.empty() || format == "mot") return WriteMotFiles(tracks, out, overwrite);
  auto target = formats::ParseFormat(format);
  if (!target) return Fail(target.error());
  if (tracks.size() != 1)
    return Fail(fmt::format("{} sequences cannot be written as one {} dataset: write them as mot, or track one "
                            "sequence at a time",
                            tracks.size(), format));
  const TrackSequence& sequence = tracks[0];
  Dataset dataset = set.dataset ? *set.dataset : DatasetOfBoxes(sequence);
  for (Sample& sample : dataset.samples)
    for (Object& object : sample.objects) object.track_id.reset();
  for (const TrackBox& row : sequence.rows) {
    if (row.frame < 1 || row.frame > static_cast<int>(dataset.samples.size()))
      return Fail(fmt::format("track row of frame {} beyond the {} frames of the input", row.frame, dataset.samples.size()));
    Sample& sample = dataset.samples[row.frame - 1];
    if (set.dataset && row.source >= 0) {
      if (row.source >= static_cast<int>(sample.objects.size()))
        throw std::logic_error("WriteTracks: a track row lost its source object");
      sample.objects[row.source].track_id = row.id;
    } else {  // a MOT input, or a box interpolated into a gap: a new object
      Object object;
      object.category_id = 1;
      object.geometry = row.box;
      object.score = row.score;
      object.track_id = row.id;
      if (set.dataset) {
        object.category_id = row.category;
        object.attributes["interpolated"] = true;
        report.Count("boxes interpolated into track gaps written as new objects");
      }
      sample.objects.push_back(std::move(object));
    }
  }
  formats::WriteOptions write;
  write.format = *target;
  write.images = formats::ImageMode::kNone;
  write.overwrite = overwrite;
  return formats::Write(dataset, out, write, report);
}

}  // namespace graspkit::motion
