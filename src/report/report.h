// report.json: inputs, effective flags, per-stage energies by term and integrability
// measures, totals. Energies are the paper's E (Eq. 16) = 2 x Ceres' cost.
#ifndef IPVF_REPORT_REPORT_H_
#define IPVF_REPORT_REPORT_H_

#include <map>
#include <string>

#include "pipeline/field_pipeline.h"

namespace ipvf {

std::string BuildReportJson(const FieldInputs& inputs, const FieldRun& run,
                            const std::map<std::string, std::string>& flags, double total_seconds);

}  // namespace ipvf

#endif  // IPVF_REPORT_REPORT_H_
