#pragma once
// The input model's colours and texture coordinates, carried to the result at export. The model
// store holds geometry only, so they are read again from the model file, which must still be the
// bytes that were loaded (its sha256 in the model's "source"): a file changed since is not used.
#include <string>

#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/vertex_attributes.h"

namespace planner::fat_grafting {

struct CarriedAttributes {
    VertexAttributes attributes;  // #V of the result rows each, or none; textureImage absolute
    std::string note;             // why the file's colours or texture are not carried ("" = they are, or it has none)
};

// `inputSource`: the model's metadata "source" ({path, unit, scale, sha256}); `inputDm` the model as
// loaded (dm), `madeDm` the surface the result was made from before the solver moved it (the
// refined, remeshed model, or the input itself), with as many vertices as the result.
CarriedAttributes carriedAttributes(const Json& inputSource, const TriMesh& inputDm, const TriMesh& madeDm);

}  // namespace planner::fat_grafting
