// Princeton Segmentation Benchmark runner: the PCL peers (see pcl_methods.h for the parameters).
// Its own translation unit: PCL's headers stay away from CGAL's, and the runner builds without
// PCL when this file is left out.
#include "psb/pcl_methods.h"

#include "psb/mesh.h"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/cpc_segmentation.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {
namespace {

using Point_pcl = pcl::PointXYZRGBA;

class Pcl_method : public Point_method {
public:
  Pcl_method(const Pcl_parameters& parameters, bool cpc) : p_(parameters), cpc_(cpc) {
    // CPC reports every cutting level with print_info: keep the runner's output readable.
    // (Once: PCL's verbosity is a global, and methods are made on several threads.)
    static std::once_flag quiet;
    std::call_once(quiet, [] { pcl::console::setVerbosityLevel(pcl::console::L_WARN); });
  }

  bool needs_normals() const override { return true; }

  std::vector<int> segment(const Point_list& points, const Point_list* normals, const Method_parameters&,
                           Stage_times&) override {
    if (!normals || normals->size() != points.size())
      throw std::invalid_argument(std::string(cpc_ ? "pcl_cpc" : "pcl_lccp") + ": needs one normal per point");
    const double diagonal = bounding_box_diagonal(points);
    if (!(diagonal > 0)) return std::vector<int>(points.size(), 0);
    const float voxel = static_cast<float>(p_.voxel_resolution * diagonal);
    const float seed = static_cast<float>(p_.seed_resolution * diagonal);

    pcl::PointCloud<Point_pcl>::Ptr cloud(new pcl::PointCloud<Point_pcl>);
    pcl::PointCloud<pcl::Normal>::Ptr normal_cloud(new pcl::PointCloud<pcl::Normal>);
    cloud->resize(points.size());
    normal_cloud->resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      Point_pcl& q = (*cloud)[i];
      q.x = static_cast<float>(points[i][0]);
      q.y = static_cast<float>(points[i][1]);
      q.z = static_cast<float>(points[i][2]);
      q.r = q.g = q.b = 0;
      q.a = 255;
      const auto& n = (*normals)[i];
      (*normal_cloud)[i] = pcl::Normal(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
    }

    pcl::SupervoxelClustering<Point_pcl> supervoxels(voxel, seed);
    supervoxels.setUseSingleCameraTransform(false);
    supervoxels.setInputCloud(cloud);
    supervoxels.setNormalCloud(normal_cloud);
    supervoxels.setColorImportance(static_cast<float>(p_.color_importance));
    supervoxels.setSpatialImportance(static_cast<float>(p_.spatial_importance));
    supervoxels.setNormalImportance(static_cast<float>(p_.normal_importance));
    std::map<std::uint32_t, pcl::Supervoxel<Point_pcl>::Ptr> clusters;
    supervoxels.extract(clusters);
    if (clusters.empty()) return std::vector<int>(points.size(), 0);
    std::multimap<std::uint32_t, std::uint32_t> adjacency;
    supervoxels.getSupervoxelAdjacency(adjacency);

    // getLabeledCloud keeps the input order; label 0 marks a point without a supervoxel.
    pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = supervoxels.getLabeledCloud();
    if (labelled->size() != points.size())
      throw std::runtime_error("PCL returned " + std::to_string(labelled->size()) + " labels for " +
                               std::to_string(points.size()) + " points");
    std::vector<char> has_supervoxel(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) has_supervoxel[i] = (*labelled)[i].label != 0;
    if (cpc_) {
      pcl::CPCSegmentation<Point_pcl> cpc;
      configure(cpc, voxel, seed);
      cpc.setCutting(p_.max_cuts, p_.cutting_min_segments, static_cast<float>(p_.min_cut_score),
                     p_.locally_constrained, p_.directed_cutting, p_.clean_cutting);
      cpc.setRANSACIterations(p_.ransac_iterations);
      cpc.setInputSupervoxels(clusters, adjacency);
      cpc.segment();
      cpc.relabelCloud(*labelled);
    } else {
      pcl::LCCPSegmentation<Point_pcl> lccp;
      configure(lccp, voxel, seed);
      lccp.setInputSupervoxels(clusters, adjacency);
      lccp.segment();
      lccp.relabelCloud(*labelled);
    }
    std::vector<int> labels(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      labels[i] = has_supervoxel[i] ? static_cast<int>((*labelled)[i].label) : -1;
    return labels;
  }

private:
  void configure(pcl::LCCPSegmentation<Point_pcl>& s, float voxel, float seed) const {
    s.setConcavityToleranceThreshold(static_cast<float>(p_.concavity_tolerance_degrees));
    s.setSanityCheck(p_.sanity_check);
    s.setSmoothnessCheck(p_.smoothness_check, voxel, seed, static_cast<float>(p_.smoothness_threshold));
    s.setKFactor(p_.k_factor);
    s.setMinSegmentSize(p_.min_segment_size);
  }

  Pcl_parameters p_;
  bool cpc_;
};

}  // namespace

std::unique_ptr<Point_method> make_pcl_lccp_method(const Pcl_parameters& parameters) {
  return std::make_unique<Pcl_method>(parameters, false);
}

std::unique_ptr<Point_method> make_pcl_cpc_method(const Pcl_parameters& parameters) {
  return std::make_unique<Pcl_method>(parameters, true);
}

}  // namespace psb
