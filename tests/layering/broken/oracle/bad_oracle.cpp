// Fixture of the Layering.RejectsForbiddenIncludes test: never compiled. oracle/ may include
// core/ (line 4) but not app/ (line 6).
#include "oracle/oracle.hpp"
#include "core/scene/scene.hpp"

#include "app/commands.hpp"
