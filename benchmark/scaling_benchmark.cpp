// scaling_benchmark: time and peak memory of the whole pipeline, from points in memory to labels
// with normals estimated, over cloud sizes, on the generator's shapes and on Princeton models;
// with PCL built (-DLCCH_WITH_PCL=ON), PCL's LCCP and CPC on the same clouds.
//
//   scaling_benchmark [--sizes 10000,50000,200000,1000000] [--shapes snowman,table]
//                     [--psb DIR --models 1,141] [--runs 5] [--sequential] [--no-pcl]
//                     [--pcl-voxel R] [--pcl-seed S] [--markdown FILE]
//
// Every (cloud, size, method) runs in a child process of its own (this program, re-executed with
// --child), so that its peak resident memory (getrusage of the child) is its own; the child
// makes the cloud, then times `--runs` calls and prints them; the table gives the medians. The
// fitted exponent is the least-squares slope of log(median total time) against log(points).

#include "psb/mesh.h"
#include "psb/sampling.h"
#ifdef LCCH_HAVE_PCL
#include "psb/pcl_methods.h"
#endif

#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

namespace {

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while(std::getline(in, item, ','))
    if(!item.empty())
      out.push_back(item);
  return out;
}

// A cloud: "shape:NAME" (the generator, seed 1) or "psb:ID" (the runner's sampling, seed 1).
std::vector<Point> make_cloud(const std::string& spec, std::size_t n, const std::string& psb_dir)
{
  std::vector<Point> points;
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), name = spec.substr(colon + 1);
  if(kind == "shape")
  {
    for(LS::Sample_shape s : LS::all_sample_shapes())
      if(LS::to_string(s) == name)
        return LS::generate_sample_shape<K>(s, n, 1).points;
    throw std::invalid_argument("unknown shape " + name);
  }
  if(kind == "psb")
  {
    const int model = std::stoi(name);
    const psb::Mesh mesh = psb::read_off(psb_dir + "/off/" + name + ".off");
    const psb::Samples samples = psb::sample_uniform(mesh, n, psb::model_seed(1, model));
    for(const auto& p : samples.points)
      points.emplace_back(p[0], p[1], p[2]);
    return points;
  }
  throw std::invalid_argument("bad cloud " + spec);
}

// One line per run: total seconds, then the simplification and the six stages, working points,
// segments.
int child(const std::string& spec, std::size_t n, int runs, const std::string& method, bool sequential,
          const std::string& psb_dir, double pcl_voxel, double pcl_seed)
{
  const std::vector<Point> points = make_cloud(spec, n, psb_dir);
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  if(method == "lcch")
  {
    for(int r = 0; r < runs; ++r)
    {
      std::vector<int> labels(points.size(), -1);
      LS::Segmentation_report report;
      const auto np = LP::combine(
        CGAL::parameters::point_map(CGAL::make_property_map(const_cast<std::vector<Point>&>(points))),
        LP::segmentation_report(&report));
      CGAL::Real_timer timer;
      timer.start();
      const std::size_t K = sequential
                              ? LS::segment_point_set<CGAL::Sequential_tag>(indices, CGAL::make_property_map(labels), np)
                              : LS::segment_point_set<CGAL::Parallel_if_available_tag>(
                                  indices, CGAL::make_property_map(labels), np);
      const double total = timer.time();
      std::cout << total << " " << report.simplification_seconds;
      for(double s : report.seconds)
        std::cout << " " << s;
      std::cout << " " << report.working_points << " " << K << "\n";
    }
    return 0;
  }
#ifdef LCCH_HAVE_PCL
  // The PCL peers get oriented normals estimated beforehand, as in psb_benchmark; their time is
  // reported apart (second column), not in the peers' total.
  std::vector<std::pair<Point, K::Vector_3>> pwn;
  for(const Point& p : points)
    pwn.emplace_back(p, K::Vector_3(0, 0, 0));
  CGAL::Real_timer normal_timer;
  normal_timer.start();
  LS::estimate_normals(pwn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, K::Vector_3>>())
                              .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point, K::Vector_3>>()));
  const double normal_seconds = normal_timer.time();
  psb::Point_list list, normals;
  for(const auto& p : pwn)
  {
    list.push_back({{p.first.x(), p.first.y(), p.first.z()}});
    normals.push_back({{p.second.x(), p.second.y(), p.second.z()}});
  }
  psb::Pcl_parameters parameters;
  if(pcl_voxel > 0.)
    parameters.voxel_resolution = pcl_voxel;
  if(pcl_seed > 0.)
    parameters.seed_resolution = pcl_seed;
  std::unique_ptr<psb::Point_method> m =
    method == "pcl_lccp" ? psb::make_pcl_lccp_method(parameters) : psb::make_pcl_cpc_method(parameters);
  for(int r = 0; r < runs; ++r)
  {
    psb::Stage_times times;
    CGAL::Real_timer timer;
    timer.start();
    const std::vector<int> labels = m->segment(list, &normals, psb::Method_parameters(), times);
    const double total = timer.time();
    int K = 0;
    for(int l : labels)
      K = (std::max)(K, l + 1);
    std::cout << total << " " << normal_seconds << " 0 0 0 0 0 0 " << points.size() << " " << K << "\n";
  }
  return 0;
#else
  (void)pcl_voxel;
  (void)pcl_seed;
  std::cerr << "scaling_benchmark: built without PCL\n";
  return 1;
#endif
}

struct Measure
{
  std::vector<std::vector<double>> runs; // per run: total, simplification, 6 stages, working, segments
  double peak_mb = 0.;
  bool ok = false;
};

double median(std::vector<double> v)
{
  if(v.empty())
    return 0.;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

Measure measure(const std::string& self, const std::string& spec, std::size_t n, int runs, const std::string& method,
                bool sequential, const std::string& psb_dir, const std::string& pcl_voxel, const std::string& pcl_seed)
{
  Measure m;
  int fd[2];
  if(pipe(fd) != 0)
    throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if(pid == 0)
  {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    const std::string size = std::to_string(n), count = std::to_string(runs);
    std::vector<const char*> args = {self.c_str(), "--child", spec.c_str(), size.c_str(), count.c_str(),
                                     method.c_str(), sequential ? "1" : "0", psb_dir.c_str(),
                                     pcl_voxel.c_str(), pcl_seed.c_str(), nullptr};
    execv(self.c_str(), const_cast<char* const*>(args.data()));
    _exit(127);
  }
  close(fd[1]);
  std::string text;
  char buffer[4096];
  ssize_t got;
  while((got = read(fd[0], buffer, sizeof buffer)) > 0)
    text.append(buffer, std::size_t(got));
  close(fd[0]);
  int status = 0;
  struct rusage usage;
  wait4(pid, &status, 0, &usage);
  m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  m.peak_mb = double(usage.ru_maxrss) / 1024.;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream l(line);
    std::vector<double> row;
    double v;
    while(l >> v)
      row.push_back(v);
    if(row.size() == 10)
      m.runs.push_back(row);
  }
  m.ok = m.ok && !m.runs.empty();
  return m;
}

double column_median(const Measure& m, std::size_t c)
{
  std::vector<double> v;
  for(const auto& r : m.runs)
    v.push_back(r[c]);
  return median(v);
}

// Least-squares slope of log t against log n.
double exponent(const std::vector<std::pair<double, double>>& nt)
{
  if(nt.size() < 2)
    return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for(const auto& p : nt)
  {
    const double x = std::log(p.first), y = std::log(p.second);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double k = double(nt.size());
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 10 && std::string(argv[1]) == "--child")
  {
    try
    {
      return child(argv[2], std::size_t(std::atof(argv[3])), std::atoi(argv[4]), argv[5], std::string(argv[6]) == "1",
                   argv[7], std::atof(argv[8]), std::atof(argv[9]));
    }
    catch(const std::exception& e)
    {
      std::cerr << "scaling_benchmark: " << e.what() << "\n";
      return 1;
    }
  }
  std::vector<std::string> sizes = {"10000", "50000", "200000", "1000000"};
  std::vector<std::string> shapes = {"snowman", "table"};
  std::vector<std::string> models;
  std::string psb_dir, markdown;
  // Supervoxel resolutions of the PCL peers, relative to the bounding-box diagonal; "0": the
  // runner's (psb::Pcl_parameters).
  std::string pcl_voxel = "0", pcl_seed = "0";
  int runs = 5;
  bool sequential = false, pcl = true;
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const auto value = [&]() -> std::string {
      if(a + 1 >= argc)
        throw std::invalid_argument(arg + " needs a value");
      return argv[++a];
    };
    try
    {
      if(arg == "--sizes")
        sizes = split(value());
      else if(arg == "--shapes")
        shapes = split(value());
      else if(arg == "--psb")
        psb_dir = value();
      else if(arg == "--models")
        models = split(value());
      else if(arg == "--runs")
        runs = std::max(1, std::atoi(value().c_str()));
      else if(arg == "--sequential")
        sequential = true;
      else if(arg == "--no-pcl")
        pcl = false;
      else if(arg == "--markdown")
        markdown = value();
      else if(arg == "--pcl-voxel" || arg == "--pcl-seed")
      {
        std::string& target = arg == "--pcl-voxel" ? pcl_voxel : pcl_seed;
        target = value();
        char* end = nullptr;
        const double v = std::strtod(target.c_str(), &end);
        if(end == target.c_str() || *end != '\0' || !(v > 0.) || !std::isfinite(v))
          throw std::invalid_argument(arg + " expects a positive number, got '" + target + "'");
      }
      else
      {
        std::cerr << "usage: scaling_benchmark [--sizes 10000,50000,200000,1000000] [--shapes snowman,table]\n"
                     "       [--psb DIR --models 1,141] [--runs 5] [--sequential] [--no-pcl]\n"
                     "       [--pcl-voxel R] [--pcl-seed S] [--markdown FILE]\n"
                     "  --pcl-voxel, --pcl-seed: supervoxel resolutions of the PCL peers, relative to the\n"
                     "  bounding-box diagonal (default: the runner's, psb::Pcl_parameters)\n";
        return arg == "-h" || arg == "--help" ? 0 : 2;
      }
    }
    catch(const std::exception& e)
    {
      std::cerr << "scaling_benchmark: " << e.what() << "\n";
      return 2;
    }
  }
  std::vector<std::string> clouds;
  for(const auto& s : shapes)
    clouds.push_back("shape:" + s);
  if(!psb_dir.empty())
    for(const auto& m : models)
      clouds.push_back("psb:" + m);
  std::vector<std::string> methods = {"lcch"};
#ifdef LCCH_HAVE_PCL
  if(pcl)
  {
    methods.push_back("pcl_lccp");
    methods.push_back("pcl_cpc");
  }
#else
  (void)pcl;
#endif
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if(len <= 0)
    return 1;
  self[len] = 0;

  std::ostringstream table;
  table << std::fixed;
  table << "| cloud | points | working points | segments | simplification | stage 0 | 1 | 2 | 3 | 4 | 5 | total (s) | peak RSS (MB)";
  for(std::size_t m = 1; m < methods.size(); ++m)
    table << " | " << methods[m] << " (s) | " << methods[m] << " RSS (MB)";
  if(methods.size() > 1)
    table << " | PCL's normals (s)";
  table << " |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|";
  for(std::size_t m = 1; m < methods.size(); ++m)
    table << "---|---|";
  if(methods.size() > 1)
    table << "---|";
  table << "\n";
  std::ostringstream fits;
  for(const auto& cloud : clouds)
  {
    std::map<std::string, std::vector<std::pair<double, double>>> nt;
    for(const auto& size_text : sizes)
    {
      const std::size_t n = std::size_t(std::atof(size_text.c_str()));
      std::vector<Measure> ms;
      for(const auto& method : methods)
      {
        ms.push_back(measure(self, cloud, n, runs, method, sequential, psb_dir, pcl_voxel, pcl_seed));
        if(ms.back().ok)
          nt[method].emplace_back(double(n), column_median(ms.back(), 0));
        std::cerr << cloud << " " << n << " " << method << ": "
                  << (ms.back().ok ? std::to_string(column_median(ms.back(), 0)) + " s" : std::string("failed"))
                  << "\n";
      }
      const Measure& l = ms.front();
      table << "| " << cloud << " | " << n << " | ";
      if(!l.ok)
        table << "failed | | | | | | | | | | |";
      else
      {
        table << std::setprecision(0) << column_median(l, 8) << " | " << column_median(l, 9) << " | "
              << std::setprecision(3) << column_median(l, 1);
        for(std::size_t s = 0; s < 6; ++s)
          table << " | " << column_median(l, 2 + s);
        table << " | **" << column_median(l, 0) << "** | " << std::setprecision(0) << l.peak_mb;
      }
      for(std::size_t m = 1; m < ms.size(); ++m)
      {
        if(ms[m].ok)
          table << " | " << std::setprecision(3) << column_median(ms[m], 0) << " | " << std::setprecision(0)
                << ms[m].peak_mb;
        else
          table << " | failed | ";
      }
      if(ms.size() > 1)
      {
        // The normals the PCL peers are given, estimated once per run before the peer (not in its total).
        if(ms[1].ok)
          table << " | " << std::setprecision(3) << column_median(ms[1], 1);
        else
          table << " | failed";
      }
      table << " |\n";
    }
    for(const auto& e : nt)
      if(e.second.size() >= 2)
        fits << "- " << cloud << ", " << e.first << ": time grows as n^" << std::setprecision(2) << std::fixed
           << exponent(e.second) << " over " << e.second.size() << " sizes\n";
  }
  std::ostringstream out;
  out << "Command: `";
  for(int a = 0; a < argc; ++a)
    out << (a ? " " : "") << argv[a];
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  out << "` on " << host << " (" << sysconf(_SC_NPROCESSORS_ONLN) << " cores).\n\n";
  out << "Median of " << runs << " runs, " << (sequential ? "one thread" : "all threads")
      << ", end to end from points in memory to labels, normals estimated (PCL: normals given, their "
         "estimation timed apart in the last column); peak RSS of the process that made the cloud and ran.";
#ifdef LCCH_HAVE_PCL
  if(methods.size() > 1)
  {
    const psb::Pcl_parameters runner;
    out << " PCL supervoxels: voxel resolution "
        << (pcl_voxel == "0" ? std::to_string(runner.voxel_resolution) : pcl_voxel) << " and seed resolution "
        << (pcl_seed == "0" ? std::to_string(runner.seed_resolution) : pcl_seed) << " of the bounding-box diagonal"
        << (pcl_voxel == "0" && pcl_seed == "0" ? " (the runner's)." : ".");
  }
#endif
  out << "\n\n"
      << table.str() << "\n" << fits.str();
  std::cout << out.str();
  if(!markdown.empty())
  {
    std::ofstream f(markdown);
    f << out.str();
    if(!f)
    {
      std::cerr << "scaling_benchmark: cannot write " << markdown << "\n";
      return 1;
    }
  }
  return 0;
}
