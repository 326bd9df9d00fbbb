// ---------------------------------------------------------------------------------------------
// Transcription of the thesis's listing Appendix F (common_fns.cpp).
// For interoperability tests only: this is a peer the project's robots must work with, not part of
// the project. Compiled as C++98 (it uses a global named 'begin', as 2008 compilers allowed) with
// warnings off.
// Repaired, and only where the text extraction broke the listing: page numbers and running heads
// removed; indentation restored (clang-format); comment boxes rejoined; trailing comments that had
// fallen onto their own line put back. Behaviour, known defects included (unchecked token counts,
// strToInt's 0 on garbage, the coupled-selection update's parenthesis), is the listing's.
// ---------------------------------------------------------------------------------------------
/******************************************************************
* common_fns
* Programmer: Zachary Zaccagni
* Common functions shared by both Controller/Observer and *
* Server/Robot applications
******************************************************************/
#include <iostream>
#include <vector>   // For vectors
#include <sstream>  // For stringstream
#include <cmath>    // For pow()
#include "PracticalSocket.h"  // For Socket, ServerSocket, and SocketException
#include "common_fns.h"
using namespace std;
/***************************************************************
* Function: explodeStr
* split a null-terminated character array on a given character
* into a vector of strings. Vector is passed by reference and
* cleared each time. number of strings split out is returned.
* function by William S. Lear [email protected]
* on mail.python.org/pipermail/python-list/1999-May/002439.html
* example call: explodeStr(v, line.c_str(), '|');
* Receives: vector<string>& v (holds the split out strings)
*   const char* s (str to work on)
*   char c (delimiter)
* Returns: size of vector
***************************************************************/
int explodeStr(vector<string> &v, const char *s, char c) {
  v.clear();
  while (true) {
    const char *begin = s;
    while (*s != c && *s) { ++s; }
    v.push_back(string(begin, s));
    if (!*s) { break; }
    if (!*++s) {
      v.push_back("");
      break;
    }
  }
  return v.size();
}
/***************************************************************
* Function: implodeStr
* glues together each element of a string vector using the "glue"
* char specified. Returns a string which contains all the
* vector elements in the same order as their index.
* modified from function by Sang-drax (member in forum)
* on cboard.cprogramming.com/archive/index.php/t-64181.html
* example call: implodeStr(v, '|');
* Receives: vector<string>& v (vector to work on)
*   char glue (seperator, defaults to empty str)(optional)
* Returns: nothing
***************************************************************/
string implodeStr(vector<string> v, char glue) {
  stringstream out;
  for (unsigned int p = 0; p < v.size() - 1; ++p) out << v[p] << glue;
  out << v[v.size() - 1];
  return out.str();
}
/***************************************************************
* Function: strUpper
* transform function to convert an entire string to uppercase
* transform statement from function by Danny Kalev, author of
* C++ Professional Programmer's Handbook (Que, 1999,ISBN:0789720221)
* example call for string conversion:
* strUpper(s)
* Receives: string s (string to convert)
* Returns: nothing
***************************************************************/
void strUpper(string &s) {
  transform(s.begin(), s.end(), s.begin(), (int (*)(int))toupper);
}
/***************************************************************
* Function: strLower
* transform function to convert an entire string to lowercase
* transform statement from function by Danny Kalev, author of
* C++ Professional Programmer's Handbook (Que, 1999,ISBN:0789720221)
* example call for string conversion:
* strLower(s)
* Receives: string s (string to convert)
* Returns: nothing
***************************************************************/
void strLower(string &s) {
  transform(s.begin(), s.end(), s.begin(), (int (*)(int))tolower);
}
/***************************************************************
* Function: strToInt
* converts a string to int using string streams
* provided by cprogramming.com - Alexander Allain
* call eg: if (strToInt(s1, result)){}
* Receives: const string &s (string to convert)
*   unsigned int &i (int to put it into)
* Returns: true (if successful), false (if not)
***************************************************************/
bool strToInt(const string &s, unsigned int &i) {
  istringstream myStream(s);
  if (myStream >> i)
    return true;
  else
    return false;
}
/***************************************************************
* Function: strToInt (overload)
* converts a string to int using string streams.
* programmer should ensure that str contains integer before
* calling. This is primarily used inline for streams.
* modified from function provided by Alexander Allain
* - cprogramming.com.
* call eg: strToInt(s1)
* Receives: const string &s (string to convert)
* Returns: int i
***************************************************************/
int strToInt(const string &s) {
  int i;
  istringstream myStream(s);
  if (myStream >> i)
    return i;
  else
    return 0;
}
/***************************************************************
* Function: strToFloat
* converts a string to float using string streams.
* programmer should ensure that str contains float before
* calling. This is primarily used inline for streams.
* modified from function provided by Alexander Allain
* - cprogramming.com.
* call eg: strToFloat(s1)
* Receives: const string &s (string to convert)
* Returns: int i
***************************************************************/
float strToFloat(const string &s) {
  float i;
  istringstream myStream(s);
  if (myStream >> i)
    return i;
  else
    return 0;
}
/***************************************************************
* Function: roundFloat
* To round Value to NumPlaces decimal places.
* modified from function provided by Br. David Carlson at
* cis.stvincent.edu in his tutorials..
* Receives: value (a floating point number)
*   numPlaces (a positive integer giving the number of
*   decimal places to which to round the answer)
* Returns: a rounded float number
***************************************************************/
float roundFloat(float value, int numPlaces) {
  float factor;
  int temp;
  factor = pow(10.0, numPlaces);
  temp = (int)(value * factor + 0.5);
  return temp / factor;
}
