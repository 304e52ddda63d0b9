#pragma once
// Reading and writing robot models. The YAML format is documented in docs/model-format.md; CASPR
// XML models are read by io/caspr.hpp. Every reader throws ModelError naming file, line and key.
// loadModel (either format) is in src/io/model_io.cpp, the YAML format in src/io/model_yaml.cpp.

#include <string>

#include "trispace/io/caspr.hpp"
#include "trispace/model/model.hpp"

namespace trispace {

// A trispace YAML model file.
Model loadModelYaml(const std::string& path);
// The same from text; sourceName is used in error messages.
Model parseModelYaml(const std::string& text, const std::string& sourceName = "<string>");

// Writes a model in the YAML format (round-trips through loadModelYaml).
std::string modelToYaml(const Model& model);
void saveModelYaml(const Model& model, const std::string& path);

// Any supported model: format "yaml", "caspr" (a directory of CASPR XML files) or "auto"
// (a directory is CASPR, anything else YAML). caspr: the cable set, operational set and effort
// bound to use for a CASPR model (ignored for YAML).
Model loadModel(const std::string& path, const std::string& format = "auto", const CasprOptions& caspr = {});

}  // namespace trispace
