#pragma once

// Internal to fdp_facegen: numbers as the VRML writer puts them in text, so the model can hold exactly what a
// reader of the file gets back.

namespace fdp::facegen::detail {

// Writes `value` with 6 significant digits, exactly as printf("%g") would, several times faster. Writes at
// most 14 characters and returns the end.
char* formatFloat6(char* p, float value);

// The float a reader gets for `value` as formatFloat6 writes it (the decimal rounded to the nearest double,
// then to the nearest float, as the fdpedit reader and strtod-based readers do). Writing the result again gives
// the same text, so the file does not change.
float asWritten(float value);

}  // namespace fdp::facegen::detail
