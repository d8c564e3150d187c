#include "io/case_parameter.h"

#include "io/model_from_case.h"

#include <fmt/format.h>

#include <memory>

namespace rotorad {

analysis::CaseParameter case_parameter(const std::string& name_or_path, const std::vector<std::string>& overrides,
                                       const std::string& key, std::shared_ptr<const Model> base) {
  analysis::CaseParameter p;
  p.name = key;
  // the case file is read and parsed once; each rebuild copies the parsed document
  const CaseDocument document(name_or_path, overrides);
  p.value = document.number(key);
  p.coefficient = ad::model_coefficient_of_key(key);  // exact partials where the model carries it
  p.rebuild = [document, key, base](double value) {
    // a TOML float in every case (an exponent), so that a float key never reads an integer
    const std::string with = fmt::format("{}={:.17e}", key, value);
    analysis::RebuiltCase r;
    try {
      r.c = document.build({with});
    } catch (const CaseError& e) {
      throw CaseError(e.file(), key,
                      fmt::format("cannot differentiate about this value: the case refuses {} = {:.17g} ({}: {})", key,
                                  value, e.key(), e.reason()));
    }
    std::vector<std::string> warnings;
    r.model = std::make_shared<const Model>(build_model(r.c, ModelBuildOptions{DownwashCache::kReadOnly, base.get()}, &warnings));
    return r;
  };
  return p;
}

}  // namespace rotorad
