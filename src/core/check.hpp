#pragma once
// One check macro for broken internal contracts (preconditions, invariants). It always throws
// littoral::ContractError carrying the condition, the place and a message, so that tests can
// assert on it; it is never used for bad user input (see error.hpp).

#include <stdexcept>
#include <string>

namespace littoral {

class ContractError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throw_contract_error(const char* condition, const char* file, int line,
                                       const std::string& message);

}  // namespace littoral

#define LITTORAL_CHECK(condition, message)                                              \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      ::littoral::throw_contract_error(#condition, __FILE__, __LINE__, (message));      \
    }                                                                                   \
  } while (false)
