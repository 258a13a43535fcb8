#include <iostream>
#include "common/version.h"
int main() { std::cout << filosim::version() << "\n"; }
