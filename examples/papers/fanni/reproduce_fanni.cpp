// Paper 003 (Fanni, Al-Salem, Abdel-Rahman 2000) reproduced: every published number beside ours.
// The same as `mintime reproduce fanni --no-plots`, from C++.
#include <cstdio>

#include "mintime/reproduce/fanni.hpp"

int main() {
  const auto reproduction = mintime::reproduce::reproduce_fanni();
  std::fputs(mintime::io::records_to_text(reproduction.records).c_str(), stdout);
  return 0;
}
