#include "import_util.hpp"
