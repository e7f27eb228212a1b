// The lab server's table of a lab's student functions (server.hpp). Compiled once per
// lab with RASTERLAB_REMOTE_CALLS naming calls/labNN.inc (grader/CMakeLists.txt), as a
// source of the server program, so its static initialiser always runs.
#include "remote/server.hpp"

#define RASTERLAB_REMOTE_INCLUDES
#include RASTERLAB_REMOTE_CALLS
#undef RASTERLAB_REMOTE_INCLUDES

#define RASTERLAB_REMOTE_UNPAREN(...) __VA_ARGS__
// First pass: the class types' Wire specialisations, at namespace scope.
#define RASTERLAB_REMOTE_FUNCTION(NAME, RET, PARAMS, ARGS, ID)
#include RASTERLAB_REMOTE_CALLS
#undef RASTERLAB_REMOTE_FUNCTION
#undef RASTERLAB_REMOTE_FIELDS

// Second pass: one table entry per function.
#define RASTERLAB_REMOTE_FIELDS(...)
#define RASTERLAB_REMOTE_FUNCTION(NAME, RET, PARAMS, ARGS, ID) \
    ::rasterlab::remote::add_function(                         \
        ID, &::rasterlab::remote::handle<static_cast<RASTERLAB_REMOTE_UNPAREN RET(*) PARAMS>(&NAME)>);
namespace {
[[maybe_unused]] const bool registered = [] {
#include RASTERLAB_REMOTE_CALLS
    return true;
}();
}  // namespace
