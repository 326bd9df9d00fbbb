// ---------------------------------------------------------------------------------------------
// Transcription of the thesis's listing Appendix E (mdefs.h).
// For interoperability tests only: this is a peer the project's robots must work with, not part of
// the project. Compiled as C++98 (it uses a global named 'begin', as 2008 compilers allowed) with
// warnings off.
// Repaired, and only where the text extraction broke the listing: page numbers and running heads
// removed; indentation restored (clang-format); comment boxes rejoined; trailing comments that had
// fallen onto their own line put back; the values of IGNORE_SELF_BC and (commented out)
// LOG_ALL_MESSAGES put back on their #define lines. Behaviour, known defects included (unchecked
// token counts, strToInt's 0 on garbage, the coupled-selection update's parenthesis), is the
// listing's.
// ---------------------------------------------------------------------------------------------
/********************************************************************
* FILE: mdefs.h
* This file contains the program macro definitions, macro functions, *
* typedefs, and function declarations used
*********************************************************************/
#ifndef MDEFS_H
#define MDEFS_H
#define UDP_PORT 8025  // UDP port
#define TCP_PORT 8100  // TCP port
#define BUFFER_SIZE 512
#define BROADCAST_ADD "192.168.3.255"  // robot network
#define MAX_ROWS_COLS 100              // maximum # of rows or cols for map
/* configuration settings: TRUE or FALSE */
#define IGNORE_SELF_BC true          /* ignore broadcasts from self */
#define DISPLAY_MSG_TO_CONSOLE false /* print all messages to console */
#define DISPLAY_MSG_DEBUG true       /* print debug messages to console */
//#define LOG_ALL_MESSAGES false /* save log of all communication */
//#define LOG_FILE_NAME "comm.log" /* file name of the log file */
// used to replace bzero with memset
#define bzero(b, len) (memset((b), '\0', (len)), (void)0)
/*=============================*
*   | typedefs / structs
*   |
*=============================*/
typedef struct location_type {
  int row, col;
  bool occupied;  // occupied by robot/target?
  bool target;    // is the target here?
  string ip;      // if occupied by robot, which?
} LOCATION;
typedef struct robot_type {
  string ip;
  string name;
  LOCATION location;
  // where the robot is at on the map
  string direction;
  // direction facing
  vector<pair<float, string> > prefs;  // robot's task/target preferences
} ROBOT;
// holds ptrs to robots, map, targets, me and the udp sock
typedef struct robotsmap_data {
  UDPSocket *udpSock;  // udp socket
  ROBOT *me;
  // info on this robot
  vector<ROBOT> *robots;
  // ptr to known robots
  vector<vector<LOCATION> > *map;  // ptr to map
  vector<LOCATION> *targets;       // ptr to known targets
} ROBOTSMAP_DATA;
/*=============================*
*   | global
*   |
*=============================*/
char hostip[50];
char hostname[200];
// lengths are in meters (float), angle in radians for robots API
float squareSize;  // size of each side of each square on map
float diagDist;    // distance from 1 sqr to another diagonally
/*=============================*
*   | function declarations
*   |
*=============================*/
void _initializeHostVars(ROBOT *me);
void _displayNetInfo();
#endif
