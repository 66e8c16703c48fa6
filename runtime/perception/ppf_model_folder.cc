#include "runtime/perception/ppf_model_folder.h"

#include <algorithm>
#include <future>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/error.h"
#include "runtime/ppf/ppf_model_io.h"

namespace kg {

PpfModelFolder LoadPpfModelFolder(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) throw InputError(folder.string() + ": not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.is_regular_file() && e.path().extension() == ".h5") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  PpfModelFolder out;
  std::vector<std::future<std::shared_ptr<const PpfModel>>> indexing;  // file order
  try {
    for (const auto& f : files) {
      const BundleReader reader(f);
      if (!reader.HasSection(kPpfSection)) {
        out.skipped.push_back(f);
        continue;
      }
      if (!reader.HasSection(kGraspSection)) out.detection_only.push_back(reader.meta().name);
      const h5::Group section = reader.Section(kPpfSection);
      PpfModelData data = ReadPpfModelData(section);
      if (data.name != reader.meta().name) {
        throw InputError(f.string() + ": ppf model of '" + data.name + "' in the bundle of '" +
                         reader.meta().name + "'");
      }
      indexing.push_back(std::async(
          std::launch::async, [data = std::move(data), where = section.Where()]() mutable {
            return std::make_shared<const PpfModel>(IndexPpfModel(std::move(data), where));
          }));
    }
  } catch (...) {
    // An earlier file's indexing error comes first, as in a serial load.
    for (auto& m : indexing) m.get();
    throw;
  }
  for (auto& m : indexing) out.models.push_back(m.get());
  if (out.models.empty())
    throw InputError(folder.string() + ": no bundle with a ppf section (*.h5)");
  return out;
}

}  // namespace kg
