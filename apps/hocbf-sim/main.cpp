#include <iostream>
int main() { std::cout << "hocbf-sim (skeleton)\n"; return 0; }
