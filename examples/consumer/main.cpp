// Trims the built-in UH-60A at 100 kt and prints the eigenvalues of the 8-state body model about
// that trim (seed eq. 239-240), through the installed rotorad library; with a file name, also
// writes A and B with the state and input names to that MATLAB .mat file (through the package's
// librotorad_matio.so plugin, which the library opens on first use).
#include <rotorad/analysis/linearize.h>
#include <rotorad/core/case_error.h>
#include <rotorad/io/case_file.h>
#include <rotorad/io/matrix_export.h>
#include <rotorad/io/model_from_case.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  try {
    const rotorad::Case c = rotorad::load_case("uh60a");
    const rotorad::Model model = rotorad::build_model(c);

    rotorad::analysis::LinearizeOptions options;
    options.trim.flight.speed_kt = 100.0;
    options.reduce = rotorad::analysis::Reduction::kBody8;
    const rotorad::analysis::LinearModel linear = rotorad::analysis::linearize(c, model, options);

    std::printf("trim %s, max |F| %.3g, pitch %.4f deg\n", rotorad::to_string(linear.trim.status),
                linear.trim.result.residual_norm, linear.trim.summary.attitude.pitch_deg);
    std::printf("body8 eigenvalues (%zu states):\n", linear.model.states.size());
    for (const rotorad::linear::Mode& m : linear.modes)
      std::printf("%.6g %.6g %s\n", m.eigenvalue.real(), m.eigenvalue.imag(), m.label.c_str());
    if (argc > 1) {
      rotorad::ExportSet mat;
      mat.matrices = {{"A", linear.model.A}, {"B", linear.model.B}};
      std::vector<std::string> states, inputs;
      for (const auto& s : linear.model.states) states.push_back(s.name);
      for (const auto& s : linear.model.inputs) inputs.push_back(s.name);
      mat.name_lists = {{"states", states}, {"inputs", inputs}};
      rotorad::write_mat(argv[1], mat);
      std::printf("wrote %s\n", argv[1]);
    }
    return 0;
  } catch (const rotorad::CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {  // e.g. rotorad::analysis::TrimNotConverged
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
