#pragma once
// The payload methods' results as the payload command prints them for people (their JSON is the
// library's, armcap/report/result_json.hpp).

#include <ostream>
#include <vector>

#include "armcap/capacity/payload_methods.hpp"

namespace armcap::cli {

void print_payload(std::ostream& out, const PayloadProblem& p, const PaperPayload& r);
void print_payload(std::ostream& out, const PayloadProblem& p, const IncrementPayload& r);
void print_payload(std::ostream& out, const PayloadProblem& p, const ExactPayload& r);
void print_payload(std::ostream& out, const PayloadProblem& p, const OptimizePayload& r);

/// Each joint's utilization along the motion at `payload_kg`, as a table.
void print_utilization(std::ostream& out, const PayloadProblem& p,
                       const std::vector<JointUtilization>& u, double payload_kg);

}  // namespace armcap::cli
