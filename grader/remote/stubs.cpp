// The test program's definitions of a lab's student functions: each sends its call to
// the lab server (remote.hpp). Compiled once per lab with RASTERLAB_REMOTE_CALLS naming
// calls/labNN.inc (grader/CMakeLists.txt).
#include "remote/remote.hpp"

#define RASTERLAB_REMOTE_INCLUDES
#include RASTERLAB_REMOTE_CALLS
#undef RASTERLAB_REMOTE_INCLUDES

#define RASTERLAB_REMOTE_UNPAREN(...) __VA_ARGS__
#define RASTERLAB_REMOTE_AFTER_ID(...) __VA_OPT__(, ) __VA_ARGS__
#define RASTERLAB_REMOTE_FUNCTION(NAME, RET, PARAMS, ARGS, ID)                                           \
    RASTERLAB_REMOTE_UNPAREN RET NAME PARAMS {                                                          \
        return ::rasterlab::remote::Call<RASTERLAB_REMOTE_UNPAREN RET PARAMS>::run(ID RASTERLAB_REMOTE_AFTER_ID ARGS); \
    }
#include RASTERLAB_REMOTE_CALLS
