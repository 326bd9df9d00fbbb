// ---------------------------------------------------------------------------------------------
// Transcription of the thesis's listing Appendix G (common_fns.h).
// For interoperability tests only: this is a peer the project's robots must work with, not part of
// the project. Compiled as C++98 (it uses a global named 'begin', as 2008 compilers allowed) with
// warnings off.
// Repaired, and only where the text extraction broke the listing: page numbers and running heads
// removed; indentation restored (clang-format); comment boxes rejoined; trailing comments that had
// fallen onto their own line put back. Behaviour, known defects included (unchecked token counts,
// strToInt's 0 on garbage, the coupled-selection update's parenthesis), is the listing's.
// ---------------------------------------------------------------------------------------------
// contains declarations and macros for common_fns.h
#ifndef COMMON_FNS_H
#define COMMON_FNS_H
/*=============================*
*   | function declarations
*   |
*=============================*/
int explodeStr(vector<string> &v, const char *s, char c);
string implodeStr(vector<string> v, char glue = '\0');
void strUpper(string &s);
void strLower(string &s);
bool strToInt(const string &s, unsigned int &i);
int strToInt(const string &s);
float strToFloat(const string &s);
float roundFloat(float value, int numPlaces);
#endif
