// tinyobjloader's parser compiled from its header, for sanitizer and fuzzing builds only
// (CMakeLists.txt), so that ASan, UBSan and the fuzzer's coverage see inside it.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
