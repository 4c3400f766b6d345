// The one error hierarchy (network/errors.h): every exception type of every layer is a
// hisnet::Error on the right branch — UserError (bad input; the program exits with 2) or
// InternalError (a bug or a failed solver/compiler; exit 3).
#include <gtest/gtest.h>

#include <string>

#include "codegen/errors.h"
#include "enumeration/catalogue.h"
#include "network/errors.h"
#include "physical/errors.h"
#include "runtime/errors.h"
#include "symbolic/sparse_polynomial.h"
#include "symbolic/sparse_ring.h"

namespace hisnet {
namespace {

enum class Branch { kUser, kInternal, kOther };

// Which branch catches `error` when thrown (as main() catches them).
template <class E>
Branch branch_of(const E& error) {
  try {
    throw error;
  } catch (const UserError&) {
    return Branch::kUser;
  } catch (const InternalError&) {
    return Branch::kInternal;
  } catch (...) {
    return Branch::kOther;
  }
}

TEST(ErrorHierarchy, BadInputIsAUserError) {
  EXPECT_EQ(branch_of(ParseError("a.net", 3, 7, "bad")), Branch::kUser);
  EXPECT_EQ(branch_of(ValueError("x = 2 is out of range")), Branch::kUser);
  EXPECT_EQ(branch_of(TopologyError("dangling node")), Branch::kUser);
  EXPECT_EQ(branch_of(SingularNetworkError("no path")), Branch::kUser);
  EXPECT_EQ(branch_of(OutputLimitError(10, 5, "too many")), Branch::kUser);
  EXPECT_EQ(branch_of(runtime::ParameterError("m_s", "nan is not finite")), Branch::kUser);
  EXPECT_EQ(branch_of(runtime::OptionError("cost.step", "0 is out of range")), Branch::kUser);
  EXPECT_EQ(branch_of(runtime::ModelError("the benchmark cannot be evaluated")), Branch::kUser);
}

TEST(ErrorHierarchy, BugsAndFailedSolversOrCompilersAreInternalErrors) {
  EXPECT_EQ(branch_of(InternalError("invariant")), Branch::kInternal);
  EXPECT_EQ(branch_of(codegen::CodegenError("emit failed")), Branch::kInternal);
  EXPECT_EQ(branch_of(codegen::UnsupportedExpressionError("function tan", "tan")),
            Branch::kInternal);
  EXPECT_EQ(branch_of(codegen::CodegenBug("bad op")), Branch::kInternal);
  EXPECT_EQ(branch_of(physical::SolverError("bump", 0.1, -3, "CV_ERR_FAILURE", "msg", {})),
            Branch::kInternal);
  EXPECT_EQ(branch_of(symbolic::SparseOverflowError("overflow")), Branch::kInternal);
  EXPECT_EQ(branch_of(symbolic::SparseNotRepresentableError("1/2")), Branch::kInternal);
}

TEST(ErrorHierarchy, EveryBranchIsAHisnetError) {
  static_assert(std::is_base_of_v<Error, UserError> && std::is_base_of_v<Error, InternalError>);
  static_assert(!std::is_base_of_v<UserError, InternalError> &&
                !std::is_base_of_v<InternalError, UserError>);
  // A hisnet::Error is thrown only as one of its branches: its constructor is not public.
  static_assert(!std::is_constructible_v<Error, std::string>);
  EXPECT_THROW(throw physical::SolverError("c", 0, 0, "f", "m", {}), Error);
  EXPECT_THROW(throw runtime::ModelError("m"), Error);
}

}  // namespace
}  // namespace hisnet
