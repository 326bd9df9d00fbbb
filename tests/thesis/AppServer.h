// ---------------------------------------------------------------------------------------------
// Transcription of the thesis's listing Appendix D (AppServer.h).
// For interoperability tests only: this is a peer the project's robots must work with, not part of
// the project. Compiled as C++98 (it uses a global named 'begin', as 2008 compilers allowed) with
// warnings off.
// Repaired, and only where the text extraction broke the listing: page numbers and running heads
// removed; indentation restored (clang-format); comment boxes rejoined; trailing comments that had
// fallen onto their own line put back. Behaviour, known defects included (unchecked token counts,
// strToInt's 0 on garbage, the coupled-selection update's parenthesis), is the listing's.
// ---------------------------------------------------------------------------------------------
// contains declarations and macros for AppServer
#ifndef APPSERVER_H
#define APPSERVER_H
/*=============================*
*   | function declarations
*   |
*=============================*/
void HandleTCPClient(TCPSocket *sock, ROBOTSMAP_DATA *robotsAndMap);
void HandleUDPClient(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap);
void *TCPThread(void *robotsAndMap);           // TCP thread handling function
void *UDPThread(void *robotsAndMap);           // UDP thread handling function
void *UDPBroadcastThread(void *robotsAndMap);  // UDP bcast thread function
void sendTCP(ROBOTSMAP_DATA *robotsAndMap, string msg, int which = 9999);
void sendUDP(ROBOTSMAP_DATA *robotsAndMap, string msg);
void buildMap(vector<vector<LOCATION> > *map, int rows, int cols);
void addRobot(vector<string> *tokens, vector<ROBOT> *robots);
float vectorRowSum(const vector<float> &x, int ignoreCol);
float vectorColSum(const vector<vector<float> > &pMat, int ignoreRow, int col);
void HandleControlMsg(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap);
void HandleRobotMsg(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap, unsigned int which);
void DetermineOwnPrefs(ROBOTSMAP_DATA *robotsAndMap);
bool ComputeOwnCoupledSelectionPrefs(vector<vector<float> > *prefMatrix,
                                     ROBOTSMAP_DATA *robotsAndMap);
void SendOwnPrefs(ROBOTSMAP_DATA *robotsAndMap);
bool CheckRobotsLocs(ROBOTSMAP_DATA *robotsAndMap);
bool CheckRobotsPrefs(ROBOTSMAP_DATA *robotsAndMap);
void TaskDecision(ROBOTSMAP_DATA *robotsAndMap);
void FillPrefMatrix(ROBOTSMAP_DATA &robotsAndMap, vector<vector<float> > &prefMatrix);
void DisplayPrefMatrix(vector<vector<float> > *prefMatrix);
void ResetAllRobotsPrefs(ROBOTSMAP_DATA *robotsAndMap, bool includeSelf = false);
int DetermineConvergedNumber(vector<vector<float> > *prefMatrix, bool self);
void MoveRobotToTarget(ROBOTSMAP_DATA *robotsAndMap, unsigned int toDo, vector<LOCATION> *tars);
#endif
