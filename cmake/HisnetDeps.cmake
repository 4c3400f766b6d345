# Finds the project's dependencies (all Debian packages; see scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

# NLopt's C++ API: Debian's libnlopt-cxx-dev names its target NLopt::nlopt_cxx.
find_package(NLopt CONFIG QUIET NAMES NLopt nlopt_cxx)
if(TARGET NLopt::nlopt_cxx)
  set(HISNET_NLOPT_TARGET NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(HISNET_NLOPT_TARGET NLopt::nlopt)
else()
  message(FATAL_ERROR "NLopt (C++ API) not found: run scripts/install-deps.sh")
endif()

find_package(SUNDIALS CONFIG QUIET)

if(HISNET_BUILD_SYMBOLIC)
  # GiNaC ships only a pkg-config file. Only symbolic/ and codegen/ may link it; with
  # HISNET_BUILD_SYMBOLIC=OFF it is not even looked for.
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
endif()

if(HISNET_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# MPI (Debian's libopenmpi-dev): `mpirun -np N hisnet design` runs one study on N ranks
# (study/distributed.h). Without it hisnet builds and runs on one process as before.
find_package(MPI COMPONENTS CXX QUIET)
option(HISNET_WITH_MPI "Run design studies across MPI ranks (mpirun)" ${MPI_CXX_FOUND})
if(HISNET_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "HISNET_WITH_MPI=ON but MPI was not found: apt-get install libopenmpi-dev")
endif()

# libmatio (Debian's libmatio-dev): `--mat FILE` writes MAT-files for MATLAB, Octave and
# scipy.io.loadmat (cli/report/mat_file.h). Without it the option says how to get it.
pkg_check_modules(MATIO QUIET IMPORTED_TARGET matio)
option(HISNET_WITH_MATIO "Write MAT-files (--mat) with libmatio" ${MATIO_FOUND})
if(HISNET_WITH_MATIO AND NOT MATIO_FOUND)
  message(FATAL_ERROR "HISNET_WITH_MATIO=ON but libmatio was not found: apt-get install libmatio-dev")
endif()

# The Python module (python/, docs/PYTHON.md) with pybind11 (Debian's pybind11-dev) for the
# system python3 (Debian's python3-dev; NumPy from python3-numpy at run time). The system
# interpreter is preferred over one earlier on PATH (pyenv, a venv): the module is built for
# the python3 that Debian's python3-numpy serves. -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python3 the module is built for")
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(HISNET_PYTHON_DEFAULT ON)
else()
  set(HISNET_PYTHON_DEFAULT OFF)
endif()
option(HISNET_WITH_PYTHON "Build the Python module (import hisnet)" ${HISNET_PYTHON_DEFAULT})
if(HISNET_WITH_PYTHON AND NOT HISNET_PYTHON_DEFAULT)
  message(FATAL_ERROR "HISNET_WITH_PYTHON=ON but python3-dev or pybind11 was not found: "
                      "apt-get install python3-dev pybind11-dev python3-numpy")
endif()
