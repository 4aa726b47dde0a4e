#include "motion/asf_amc.h"

#include <cmath>

#include "motion/acclaim.h"
#include "util/error.h"
#include "util/text_scanner.h"

namespace synopsis {

AsfAmcData parse_asf_amc(std::string_view asf_text, const std::string& asf_file, std::string_view amc_text,
                         const std::string& amc_file, double scale) {
  if (!(std::isfinite(scale) && scale > 0)) throw InputError("the length scale must be a positive finite number");
  acclaim::AsfSkeleton asf = acclaim::parse_asf(asf_text, asf_file, scale);
  AsfAmcData data;
  data.motion = acclaim::parse_amc(amc_text, amc_file, asf_file, asf, scale);
  data.skeleton = std::move(asf.skeleton);
  return data;
}

AsfAmcData read_asf_amc(const std::string& asf_path, const std::string& amc_path, double scale) {
  const std::string asf = read_text_file(asf_path);
  const std::string amc = read_text_file(amc_path);
  return parse_asf_amc(asf, asf_path, amc, amc_path, scale);
}

}  // namespace synopsis
