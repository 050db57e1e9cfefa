// libFuzzer target: a small random model drawn from the fuzz bytes (tests/support/random_models.h,
// ByteChoices), meshed and checked.
//
// The first byte picks the mode: bit 0 clear draws only valid models (the retry loop of the
// generator), bit 1 clear makes the size small enough that boundary chords cannot cross another
// curve. In the safe mode (both clear) mesh() must succeed and the mesh must pass the full
// validity checker; otherwise an InputError (the model is invalid) or a MeshingError is
// accepted too, but a mesh that is returned must still be valid. The mesh is bounded
// (max_elements, time_limit) so no input can hang the run: a TimeLimitExceeded counts as a
// hang and aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "frontmesh/core.h"
#include "frontmesh/mesher.h"
#include "support/mesh_checker.h"
#include "support/random_models.h"

namespace {

[[noreturn]] void fail(const frontmesh::testing::RandomModel& m, const std::string& what) {
  std::fprintf(stderr, "mesh_model: %s\n%s\n--- model.geo ---\n%s--- options: %s\n", what.c_str(),
               m.description.c_str(), m.geo.c_str(), frontmesh::testing::options_to_arguments(m.options).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  frontmesh::testing::RandomModelOptions options;
  options.ensure_valid = (mode & 1u) == 0;
  options.coarse_safe = (mode & 2u) == 0;
  options.target_min = 20;
  options.target_max = 200;
  const bool safe = options.ensure_valid && options.coarse_safe;
  frontmesh::testing::ByteChoices choices(data + 1, size - 1);
  const frontmesh::testing::RandomModel m = frontmesh::testing::random_model(choices, options);
  frontmesh::Options mesh_options = m.options;
  mesh_options.max_elements = 5000;
  mesh_options.time_limit = 20;
  try {
    frontmesh::MeshResult r = frontmesh::mesh(m.model, mesh_options);
    const std::string problem = frontmesh::testing::check_mesh(r.mesh, m.model);
    if (!problem.empty()) fail(m, "invalid mesh: " + problem);
  } catch (const frontmesh::TimeLimitExceeded& e) {
    fail(m, std::string("time limit (a hang): ") + e.what());
  } catch (const frontmesh::InputError& e) {
    if (safe) fail(m, std::string("a valid model was rejected: ") + e.what());
  } catch (const frontmesh::MeshingError& e) {
    if (safe) fail(m, std::string("mesh() failed on a valid model: ") + e.what());
  } catch (const std::exception& e) {
    fail(m, std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
