// SPDX-License-Identifier: MIT
// Speed of the depth library's hot paths on rendered 640 x 480 scenes (RESULTS.md):
//
//   grasp: EstimateGrasp per object (everything after the depth image is read: pixels to
//          points, upper surface, normal, rule, yaw, width), one core, per rule;
//   normals: OrganizedNormals of a whole depth image (5 x 5), on every core; with PCL
//          (when built with it) the same neighbourhoods through pcl::computePointNormal as
//          the baseline, timed in the same run and compared normal by normal.
//
//   grasp_bench [--scenes N] [--repeats R] [--config scenes.yaml]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <tbb/global_control.h>

#include "core/memory.h"
#include "depth/camera_rays.h"
#include "depth/grasp_estimate.h"
#include "depth/normals.h"
#include "depth/scene.h"
#include "depth/scene_config.h"
#include "depth/scene_render.h"
#include "depth/scenes_run.h"
#include "depth/table_plane.h"

#ifdef GRASPKIT_BENCH_PCL
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif

using namespace graspkit::depth;
using Clock = std::chrono::steady_clock;

namespace {

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct Prepared {
  cv::Mat depth;
  std::vector<ObjectRegion> regions;
  std::vector<GraspRuleKind> rules;
  TablePlane table;
};

}  // namespace

int main(int argc, char** argv) {
  // As `graspkit grasp` runs: freed buffers kept for the next object.
  graspkit::KeepFreedMemory();
  int scenes = 200, repeats = 5;
  std::string config_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--scenes") scenes = std::stoi(argv[i + 1]);
    else if (flag == "--repeats") repeats = std::stoi(argv[i + 1]);
    else if (flag == "--config") config_path = argv[i + 1];
  }
  auto config = config_path.empty() ? ParseSceneConfig("seed: 3\n", "(bench)") : ReadSceneConfig(config_path);
  if (!config) {
    std::fprintf(stderr, "%s\n", config.error().message.c_str());
    return 1;
  }
  const CameraRays rays(config->camera);
  const Eigen::Isometry3d base_from_camera = config->BaseFromCamera();
  std::vector<Prepared> prepared;
  for (int s = 0; s < scenes; ++s) {
    const Scene scene = MakeScene(*config, SceneName(s));
    const RenderedScene r = RenderScene(scene, *config, rays, base_from_camera, cv::Mat(), 0);
    Prepared p;
    p.depth = r.depth;
    for (const SceneObject& o : scene.objects) {
      ObjectRegion region;
      for (int row = 0; row < r.ids.rows; ++row)
        for (int col = 0; col < r.ids.cols; ++col)
          if (r.ids.at<uint16_t>(row, col) == o.id) region.pixels.emplace_back(col, row);
      if (region.pixels.size() < 30) continue;
      p.regions.push_back(std::move(region));
      p.rules.push_back(o.rule);
    }
    p.table = PlaneFromPose(base_from_camera, r.depth, rays, r.ids > 0);
    prepared.push_back(std::move(p));
  }

  const bool only_normals = std::getenv("GRASP_BENCH_ONLY_NORMALS") != nullptr;
  // Grasp estimation, one core, each object timed alone; the best of `repeats` per object.
  RuleSet rules;
  std::map<std::string, std::vector<double>> per_rule;
  std::vector<double> every;
  size_t pixels = 0;
  for (const Prepared& p : prepared) {
    for (size_t k = 0; k < p.regions.size() && !only_normals; ++k) {
      double best = 1e9;
      for (int r = 0; r < repeats; ++r) {
        const auto start = Clock::now();
        const GraspEstimate g = EstimateGrasp(p.depth, rays, p.regions[k], p.table, p.rules[k], rules, Eigen::Vector3d::Zero());
        best = std::min(best, Ms(Clock::now() - start));
        if (!g.found) std::fprintf(stderr, "no grasp: %s\n", g.why_not.c_str());
      }
      per_rule[GraspRuleName(p.rules[k])].push_back(best);
      every.push_back(best);
      pixels += p.regions[k].pixels.size();
    }
  }
  std::printf("grasp estimation, one core, %zu objects of %d scenes (mean %.0f pixels each), best of %d:\n", every.size(),
              scenes, static_cast<double>(pixels) / every.size(), repeats);
  std::printf("| rule | objects | median ms | mean ms | max ms |\n|---|---|---|---|---|\n");
  for (auto& [rule, times] : per_rule) {
    double mean = 0;
    for (double t : times) mean += t;
    std::printf("| %s | %zu | %.4f | %.4f | %.4f |\n", rule.c_str(), times.size(), Median(times), mean / times.size(),
                *std::max_element(times.begin(), times.end()));
  }
  std::printf("| all | %zu | %.4f | | |\n\n", every.size(), Median(every));

  if (std::getenv("GRASP_BENCH_ONLY_GRASP")) return 0;
  // Normals of whole images.
  std::vector<double> normal_ms;
  const cv::Mat cloud = PointCloud(prepared[0].depth, rays);
  cv::Mat normals;
  for (int r = 0; r < 20; ++r) {
    const auto start = Clock::now();
    normals = OrganizedNormals(cloud, 2);
    normal_ms.push_back(Ms(Clock::now() - start));
  }
  std::vector<double> one_core_ms;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (int r = 0; r < 10; ++r) {
      const auto start = Clock::now();
      normals = OrganizedNormals(cloud, 2);
      one_core_ms.push_back(Ms(Clock::now() - start));
    }
  }
  std::printf("normals of a 640 x 480 depth image (5 x 5 PCA): median %.2f ms on every core, %.2f ms on one\n",
              Median(normal_ms), Median(one_core_ms));
#ifdef GRASPKIT_BENCH_PCL
  // The same neighbourhoods through PCL: computePointNormal + flipNormalTowardsViewpoint.
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl_cloud.width = cloud.cols, pcl_cloud.height = cloud.rows;
  pcl_cloud.points.resize(static_cast<size_t>(cloud.cols) * cloud.rows);
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      const cv::Vec3f v = cloud.at<cv::Vec3f>(r, c);
      pcl_cloud.points[r * cloud.cols + c] = pcl::PointXYZ(v[0], v[1], v[2]);
    }
  const auto start = Clock::now();
  std::vector<Eigen::Vector4f> pcl_normals(pcl_cloud.points.size());
  std::vector<float> pcl_curvature(pcl_cloud.points.size());
  // The valid points of the 5 x 5 neighbourhood of (r, c), as OrganizedNormals takes them.
  std::vector<int> indices;
  indices.reserve(25);
  auto Neighbourhood = [&](int r, int c) {
    indices.clear();
    for (int rr = std::max(0, r - 2); rr <= std::min(cloud.rows - 1, r + 2); ++rr)
      for (int cc = std::max(0, c - 2); cc <= std::min(cloud.cols - 1, c + 2); ++cc)
        if (cloud.at<cv::Vec3f>(rr, cc)[2] > 0) indices.push_back(rr * cloud.cols + cc);
  };
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      if (!(cloud.at<cv::Vec3f>(r, c)[2] > 0)) continue;
      Neighbourhood(r, c);
      Eigen::Vector4f plane;
      float curvature;
      pcl::computePointNormal(pcl_cloud, indices, plane, curvature);
      const pcl::PointXYZ& q = pcl_cloud.points[r * cloud.cols + c];
      pcl::flipNormalTowardsViewpoint(q, 0.f, 0.f, 0.f, plane);
      pcl_normals[r * cloud.cols + c] = plane;
      pcl_curvature[r * cloud.cols + c] = curvature;
    }
  const double pcl_ms = Ms(Clock::now() - start);
  // PCL's own routines again in double: computeMeanAndCovarianceMatrix<double>, eigen33.
  std::vector<Eigen::Vector3d> pcl_double(pcl_cloud.points.size(), Eigen::Vector3d::Zero());
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      if (!(cloud.at<cv::Vec3f>(r, c)[2] > 0)) continue;
      Neighbourhood(r, c);
      Eigen::Matrix3d covariance;
      Eigen::Vector4d centroid;
      if (indices.size() < 3 || pcl::computeMeanAndCovarianceMatrix(pcl_cloud, indices, covariance, centroid) == 0) continue;
      double eigenvalue;
      Eigen::Vector3d eigenvector;
      pcl::eigen33(covariance, eigenvalue, eigenvector);
      const pcl::PointXYZ& q = pcl_cloud.points[r * cloud.cols + c];
      if (eigenvector.dot(-Eigen::Vector3d(q.x, q.y, q.z)) < 0) eigenvector = -eigenvector;
      pcl_double[r * cloud.cols + c] = eigenvector;
    }
  double worst_double = 0, worst_double_defined = 0;
  size_t double_over = 0;
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      const cv::Vec4f n = normals.at<cv::Vec4f>(r, c);
      if (std::isnan(n[0])) continue;
      const Eigen::Vector3d& p = pcl_double[r * cloud.cols + c];
      const double d = (Eigen::Vector3d(n[0], n[1], n[2]) - p).cwiseAbs().maxCoeff();
      worst_double = std::max(worst_double, d), double_over += d > 1e-6;
    }
  (void)worst_double_defined;
  // Where the two differ by more than 1e-6, which is nearer the exact normal (the same
  // neighbourhood in double)? And how well defined is the normal there (the gap
  // between the two smallest eigenvalues, relative to the largest)?
  double worst_defined = 0, worst_graspkit = 0, worst_pcl = 0;
  size_t over = 0, compared = 0, defined = 0, pcl_nearer = 0;
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      const cv::Vec4f n = normals.at<cv::Vec4f>(r, c);
      if (std::isnan(n[0])) continue;
      const Eigen::Vector4f& p = pcl_normals[r * cloud.cols + c];
      const double d = std::max({std::abs(n[0] - p[0]), std::abs(n[1] - p[1]), std::abs(n[2] - p[2])});
      ++compared;
      std::vector<Eigen::Vector3d> hood;
      for (int rr = std::max(0, r - 2); rr <= std::min(cloud.rows - 1, r + 2); ++rr)
        for (int cc = std::max(0, c - 2); cc <= std::min(cloud.cols - 1, c + 2); ++cc) {
          const cv::Vec3f v = cloud.at<cv::Vec3f>(rr, cc);
          if (v[2] > 0) hood.emplace_back(v[0], v[1], v[2]);
        }
      const PcaResult exact = PcaNormal(hood);
      const bool well = exact.eigenvalues[1] - exact.eigenvalues[0] >= 1e-3 * exact.eigenvalues[2];
      const cv::Vec3f q = cloud.at<cv::Vec3f>(r, c);
      Eigen::Vector3d e = exact.normal;
      if (e.dot(Eigen::Vector3d(q[0], q[1], q[2])) > 0) e = -e;
      if (well) ++defined, worst_defined = std::max(worst_defined, d);
      if (d <= 1e-6) continue;
      ++over;
      const double dg = (Eigen::Vector3d(n[0], n[1], n[2]) - e).cwiseAbs().maxCoeff();
      const double dp = (Eigen::Vector3d(p[0], p[1], p[2]) - e).cwiseAbs().maxCoeff();
      worst_graspkit = std::max(worst_graspkit, dg), worst_pcl = std::max(worst_pcl, dp);
      pcl_nearer += dp < dg;
    }
  std::printf("PCL computePointNormal on the same neighbourhoods, one core: %.1f ms (graspkit on one core %.1fx faster)\n",
              pcl_ms, pcl_ms / Median(one_core_ms));
  std::printf("PCL's routines in double (computeMeanAndCovarianceMatrix<double>, eigen33): largest component difference "
              "%.2e, %zu normals over 1e-6\n",
              worst_double, double_over);
  std::printf("PCL as NormalEstimation runs it (float): %zu normals compared; %zu well defined (eigenvalue gap >= 1e-3 of the largest): largest difference %.2e; "
              "%zu differ by more than 1e-6: from the exact normal graspkit is at most %.2e away, PCL (float) %.2e; PCL "
              "nearer in %zu\n",
              compared, defined, worst_defined, over, worst_graspkit, worst_pcl, pcl_nearer);
#endif
  return 0;
}
