// libFuzzer harness (issue 9): the bytes become a file whose extension is chosen by the first
// byte (.ply, .xyz, .off, .pwn); read_point_set reads it; a small successful read (at most 300
// points) is segmented with segment_point_set. The contract checked: the only exception is
// Invalid_input_error, and a segmentation labels every point with ids 0..K-1, all used.
// Any other exception, a crash, a sanitizer report, a leak or a timeout is a finding.
//
//   clang++ -fsanitize=fuzzer,address,undefined (see test/fuzz/CMakeLists.txt)
//   fuzz_read_and_segment -max_total_time=60 -max_len=4096 test/fuzz/corpus

#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;

namespace {

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

const std::string& scratch_prefix()
{
  static const std::string prefix = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/lcch_fuzz_" + std::to_string(getpid());
  }();
  return prefix;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // CGAL's readers print to std::cerr on every malformed line: keep the fuzzer's log readable.
  std::cerr.setstate(std::ios::failbit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1)
    return 0;
  static const char* const extensions[4] = {"ply", "xyz", "off", "pwn"};
  const std::string path = scratch_prefix() + "." + extensions[data[0] % 4];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  CGAL::Point_set_3<Point> points;
  bool read = false;
  try
  {
    LS::read_point_set(path, points);
    read = true;
  }
  catch(const LS::Invalid_input_error&)
  {
    if(!points.empty())
      finding("read_point_set threw but left points in the point set");
  }
  catch(const std::exception& e)
  {
    finding(std::string("read_point_set threw something else than Invalid_input_error: ") + e.what());
  }
  std::remove(path.c_str());
  if(!read || points.size() > 300)
    return 0;

  auto label = points.add_property_map<int>("fuzz_label", -1).first;
  // Small neighborhoods so that small files get past the point count check.
  const int k = 3 + data[0] % 5;
  std::size_t K = 0;
  try
  {
    K = LS::segment_point_set<CGAL::Sequential_tag>(points, label, LP::number_of_neighbors(k));
  }
  catch(const LS::Invalid_input_error&)
  {
    for(auto idx : points)
      if(label[idx] != -1)
        finding("segment_point_set threw but wrote labels");
    return 0;
  }
  catch(const std::exception& e)
  {
    finding(std::string("segment_point_set threw something else than Invalid_input_error: ") + e.what());
  }
  if(K == 0)
    finding("segment_point_set returned 0 segments without a callback");
  std::vector<char> used(K, 0);
  for(auto idx : points)
  {
    const int l = label[idx];
    if(l < 0 || std::size_t(l) >= K)
      finding("a point has label " + std::to_string(l) + " outside 0.." + std::to_string(K - 1));
    used[std::size_t(l)] = 1;
  }
  for(char u : used)
    if(!u)
      finding("the ids are not contiguous");
  return 0;
}
