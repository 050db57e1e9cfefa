// libFuzzer target: the .geo reader and the geometry validation on arbitrary bytes.
//
// Every input must end in a model or an InputError (ParseError, InvalidGeometry, ...): any other
// exception, a crash, a sanitizer report, a leak or a time-out is a bug. The reader has its own
// limits (loop iterations, nesting, sizes; see frontmesh/geo.h), so no input can make it run
// for long.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "frontmesh/core.h"
#include "frontmesh/geo.h"
#include "frontmesh/geometry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    frontmesh::GeoDocument document = frontmesh::read_geo_string(text, "fuzz.geo");
    frontmesh::validate(document.model);
  } catch (const frontmesh::InputError&) {
    // A clear error for bad input: what the reader should do.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geo_reader: not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
