// Fixture of the Layering.RejectsForbiddenIncludes test: never compiled. Line 5 climbs out of
// core/ by a relative path; the commented-out include on line 4 is not a directive.
#include "core/engine/engine.hpp"
// #include "oracle/certify.hpp"
#include "../oracle/certify.hpp"
