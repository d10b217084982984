// The JSON report of a generation or an evaluation (keys listed in the README).
#pragma once
#include <string>

#include "core/evaluate/evaluate.hpp"
#include "core/generate/generate_cage.hpp"

namespace cagekit {

struct ModelInfo {
  std::string path;
  int vertices = 0;
  int faces = 0;
  double load_ms = 0.0;
};

// Full report of generate_cage; total_ms includes loading and writing (measured by the caller).
std::string generation_report_json(const ModelInfo& model, const CageResult& result, double total_ms);

// Report of `evaluate MESH CAGE`.
std::string evaluation_report_json(const ModelInfo& model, const std::string& cage_path,
                                   const Evaluation& evaluation, double evaluate_ms);

}  // namespace cagekit
