// ---------------------------------------------------------------------------------------------
// Transcription of the thesis's listing Appendix C (AppServer.cpp).
// For interoperability tests only: this is a peer the project's robots must work with, not part of
// the project. Compiled as C++98 (it uses a global named 'begin', as 2008 compilers allowed) with
// warnings off.
// Repaired, and only where the text extraction broke the listing: page numbers and running heads
// removed; indentation restored (clang-format); comment boxes rejoined; trailing comments that had
// fallen onto their own line put back; split string literals in _displayNetInfo rejoined; a comment
// continuation that had lost its '//' and the commented-out update (lines that had lost theirs) re-
// commented; the two callback classes' member declarations (name split from type) rejoined.
// Behaviour, known defects included (unchecked token counts, strToInt's 0 on garbage, the coupled-
// selection update's parenthesis), is the listing's.
// ---------------------------------------------------------------------------------------------
/******************************************************************
* AppServer
* Programmer: Zachary Zaccagni
* BASIC abilities: .
* Sends and Receives UDP broadcast messages
* Sends and Receives TCP broadcast messages
* Handles requests (UDP and TCP) from other
*   AppServers (robots) and the AppController.
* Sends UDP broadcast messages at specified intervals
* PURPOSE: .
* Gather info about other robots in area (running AppServer)*
* Self-organize with those other robots to aquire
*   tasks/targets.
* Special thanks to [email protected] of
* Practical Sockets for providing a simple c++ wrapper for *
* sockets, along with examples.
******************************************************************/
#include <iostream>  // For cout, cerr
#include <sstream>   // For stringstream
#include <iomanip>   // For setw
#include <vector>
#include <set>        // used in determining pref to targets
#include <list>       // used in determining pref to targets
#include <cstdlib>    // For atoi()
#include <cmath>      // For sqrt(), pow()
#include <pthread.h>  // For POSIX threads
#include <unistd.h>   // For sleep
#include <time.h>     // For time
// the following 6 are need for initialization of vars (get hostip, etc)
#include <sys/types.h>
#include <sys/socket.h>
#include <netdb.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include "PracticalSocket.h"  // For Socket, ServerSocket, and SocketException
#include "mdefs.h"            // Defines, Macros
#include "AppServer.h"
#include "common_fns.h"  // common functions
#include "acpGarcia.h"   // used in instantiating Garcia robot
int messageNum;          // used in TCP msgs, if logs/msg keeping
bool begin;              // used in signaling BEGIN
int main(int argc, char *argv[]) {
  messageNum = 1;
  begin = false;
  ROBOT me;
  vector<ROBOT> robots;
  // list of known robots
  vector<vector<LOCATION> > map;  // the map
  vector<LOCATION> targets;
  // list of known targets
  ROBOTSMAP_DATA robotsAndMap;
  // used to send info to functions
  pthread_t thread_TCP, thread_UDP_Rec;  // thread ID from pthread_create()
  pthread_t main_thr = pthread_self();   // if needed to be referenced
  robotsAndMap.me = &me;
  robotsAndMap.robots = &robots;
  robotsAndMap.map = &map;
  robotsAndMap.targets = &targets;
  _initializeHostVars(&me);
  // initialize the host variables
  // defined globally
  squareSize = 0.5;                       // size of each side of each square on map
  diagDist = 1.41421356237 * squareSize;  // distance from 1 sqr
  // to another diagonally
  if (DISPLAY_MSG_TO_CONSOLE) {
    cout << "Main thread = " << main_thr << endl;
    _displayNetInfo();
  }
  // Create TCP handling thread
  if (pthread_create(&thread_TCP, NULL, TCPThread, (void *)&robotsAndMap) != 0) {
    cerr << "Unable to create TCP handling thread" << endl;
    exit(1);
  }
  // Create UDP handling thread
  if (pthread_create(&thread_UDP_Rec, NULL, UDPThread, (void *)&robotsAndMap) != 0) {
    cerr << "Unable to create UDP handling thread" << endl;
    exit(1);
  }
  while (1)  // Run forever - core decision making for task magmnt
  {
    if (begin)  // start deciding preferences / organizing
    {
      // first, check if my loc && loc of other robots are known
      if (begin && me.location.row != 9999 && CheckRobotsLocs(&robotsAndMap)) {
        DetermineOwnPrefs(&robotsAndMap);
        SendOwnPrefs(&robotsAndMap);
        while (begin && !CheckRobotsPrefs(&robotsAndMap)) { sleep(1); }
        // check to ensure that all prefs for all robots is known
        // before continuing on to the decision making
        if (begin) {
          // now it is time to decide which robot will
          // do what. Decision making time.
          TaskDecision(&robotsAndMap);
          ResetAllRobotsPrefs(&robotsAndMap, true);
          begin = false;  // for now, run through only once.
          // needs a BEGIN to do it again.
        }
      }
      sleep((rand() % 5));
    }  // end if begin
    // temporary--used in debugging only
  }
  return 0;  // NOT REACHED
}
/***************************************************************
* Function: HandleTCPClient
* TCP message handling function - handles TCP messages
* Receives: TCPSocket *sock (tcp socket to recv from)
*   ROBOTSMAP_DATA *robotsAndMap (ptrs to robots and map
* Returns: nothing
***************************************************************/
void HandleTCPClient(TCPSocket *sock, ROBOTSMAP_DATA *robotsAndMap) {
  extern int messageNum;
  stringstream tcpMsg;
  vector<string> tokens;
  char echoBuffer[BUFFER_SIZE];
  bzero(echoBuffer, BUFFER_SIZE);  // zero out the str
  int recvMsgSize;
  unsigned int curr;  // used for determining which robot is talking
  bool robotExists = false;
  if (DISPLAY_MSG_TO_CONSOLE) {
    cout << "=== TCP RCVD (from: ";
    try {
      cout << sock->getForeignAddress() << ":";
    } catch (SocketException &e) { cerr << "Unable to get foreign address" << endl; }
    try {
      cout << sock->getForeignPort();
    } catch (SocketException &e) { cerr << "Unable to get foreign port" << endl; }
    cout << ")\n";
  }
  // receive msg until the end of transmission
  while ((recvMsgSize = sock->recv(echoBuffer, BUFFER_SIZE)) >
         0) {  // Zero means end of transmission.
    tcpMsg << echoBuffer;
  }
  tokens.clear();
  explodeStr(tokens, tcpMsg.str().c_str(), '|');
  if (DISPLAY_MSG_TO_CONSOLE) {
    cout << "=== WITH MSG #" << messageNum++ << ": " << implodeStr(tokens, '|') << "\n\n";
  }
  // CONTROL: perform action / handle command if exists
  if (tokens[0] == "CONTROL" && tokens.size() > 2) {
    HandleControlMsg(tokens, robotsAndMap);
  }
  // Other Robots are communicating (WHERE, LOC, PREF, etc)
  else if (tokens.size() > 2) {
    // check to see which robot
    for (curr = 0; curr < (*robotsAndMap->robots).size();
         curr++) {  // check if robot is in known robots
      if ((*robotsAndMap->robots).at(curr).ip == tokens[1]) {
        robotExists = true;
        break;
      }
    }
    if (!robotExists)  // robot is new, add it
    {
      addRobot(&tokens, robotsAndMap->robots);
    }
    HandleRobotMsg(tokens, robotsAndMap, curr);
  }
}
/***************************************************************
* Function: HandleUDPClient
* UDP message handling function - handles UDP messages
* Receives: vector<string> tokens (what was sent, split),
*   ROBOTSMAP_DATA *robotsAndMap (ptrs to robots and map),
* Returns: nothing
***************************************************************/
void HandleUDPClient(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap) {
  // tokens[0] could contain BEACON, LOC, etc
  // tokens[1] is the sender's ip address
  // tokens[2+] the message, if one exists
  bool robotExists = false;
  unsigned int curr;  // used for determining which robot is talking
  // check to see if robot has previously been added
  for (curr = 0; curr < (*robotsAndMap->robots).size(); curr++) {
    // check if robot is in known robots
    if ((*robotsAndMap->robots).at(curr).ip == tokens[1]) {
      robotExists = true;
      break;
    }
  }
  if (!robotExists && tokens[0] != "CONTROL")  // robot doesn't exist prior
  {
    addRobot(&tokens, robotsAndMap->robots);
  }
  if (DISPLAY_MSG_TO_CONSOLE) {
    cout << "+++ UDP RCVD (from: " << tokens[1] << " to: " << hostip << ")" << endl;
    cout << "+++ WITH MSG: " << implodeStr(tokens, '|') << "\n\n";
  }
  // CONTROL: perform action / handle command if exists
  if (tokens[0] == "CONTROL" && tokens.size() > 2) {
    HandleControlMsg(tokens, robotsAndMap);
  }
  // Other Robots are communicating
  else if (tokens.size() > 2) {
    // handle robot commands -- updated locations, prefs for targets, etc
    HandleRobotMsg(tokens, robotsAndMap, curr);
  }
}
/***************************************************************
* Function: *TCPThread
* called in creation of the TCP thread. Listens for TCP
* messages being sent to it
* Receives: void* robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void *TCPThread(void *robotsAndMap) {
  // Guarantees that thread resources are deallocated upon return
  pthread_detach(pthread_self());
  try {
    TCPServerSocket servSock(TCP_PORT);  // Socket descriptor for server
    while (1)                            // loop forever
    {
      TCPSocket *clntSock = servSock.accept();
      HandleTCPClient((TCPSocket *)clntSock, (ROBOTSMAP_DATA *)robotsAndMap);
    }
  } catch (SocketException &e) {
    cerr << e.what() << " TCP Thread" << endl;
    exit(1);
  }
  return NULL;
}
/***************************************************************
* Function: *UDPThread
* called in creation of the UDP thread. Listens for UDP
* messages being broadcasted and branches a thread for
* the UDP broadcasting
* Receives: void* robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void *UDPThread(void *robotsAndMap) {
  // Guarantees that thread resources are deallocated upon return
  pthread_detach(pthread_self());
  try {
    UDPSocket udpSock((unsigned short)UDP_PORT);  // open UDP socket
    char echoBuffer[BUFFER_SIZE];                 // Buffer for rec
    int recvMsgSize;
    // Size of received message
    string sourceAddress;
    // Address of datagram source
    unsigned short sourcePort;
    // Port of datagram source
    vector<string> tokens;
    // holds tokens from msg
    int tokenCount;
    // number of tokens in msg
    pthread_t thread_UDP_Brd;
    // thread for UDPBroadcast
    ROBOTSMAP_DATA *ptrcast = (ROBOTSMAP_DATA *)robotsAndMap;
    ptrcast->udpSock = &udpSock;
    // Create UDP Brodacasting thread
    if (pthread_create(&thread_UDP_Brd, NULL, UDPBroadcastThread, (void *)robotsAndMap) != 0) {
      cerr << "Unable to create UDP BCast thread" << endl;
      exit(1);
    }
    // Infinite loop for server to listen and handle UDP broadcasting
    // Once data is received, HandleUDPClient() to handle client request.
    // Once that communication handling is finished, as indicated
    //   by HandleUDPClient() return, resets recStrLen.
    while (1)  // loop forever
    {
      // block and look for udp messages to receive
      recvMsgSize = udpSock.recvFrom(echoBuffer, BUFFER_SIZE, sourceAddress, sourcePort);
      if (recvMsgSize <= 0)  // no bytes received or err in rec
      {
        continue;
      }
      tokenCount = explodeStr(tokens, echoBuffer, '|');
      if (tokenCount) {
        // recd some udp data. handle it
        if (IGNORE_SELF_BC)  // ignore broadcasts from self
        {
          if ((string)hostip != tokens[1]) {
            HandleUDPClient(tokens, (ROBOTSMAP_DATA *)robotsAndMap);
          }
        } else {
          HandleUDPClient(tokens, (ROBOTSMAP_DATA *)robotsAndMap);
        }
      }
      tokens.clear();
      recvMsgSize = 0;
      bzero(echoBuffer, BUFFER_SIZE);  // reset buffer
    }
  } catch (SocketException &e) {
    cerr << e.what() << " UDP Thread" << endl;
    exit(1);
  }
  return NULL;
}
/***************************************************************
* Function: *UDPBroadcastThread
* called in creation of the UDP Broadcasting thread.
* Broadcasts a beacon over UPD at random intervals.
* Receives: void* robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void *UDPBroadcastThread(void *robotsAndMap) {
  pthread_detach(pthread_self());
  string servAddress = BROADCAST_ADD;
  // broadcast address
  string echoString = "BEACON|" + (string)hostip;  // string to send
  int echoStringLen;
  // Length of str to end
  stringstream msgString;
  // used if loc is known
  time_t t1;
  // for timestamp
  srand((unsigned)time(0));
  // seed random generator
  ROBOTSMAP_DATA *ptrcast = (ROBOTSMAP_DATA *)robotsAndMap;
  try {
    while (1)  // loop forever
    {
      // if location is known, add it to the broadcast
      if (ptrcast->me->location.row != 9999)  // not default
      {
        msgString.str("");
        msgString << "|LOC|" << ptrcast->me->location.row << "|" << ptrcast->me->location.col << "|"
                  << ptrcast->me->direction;
        echoString.append(msgString.str());
      }
      echoString.append(1, '\0');
      echoStringLen = echoString.length();
      (void)time(&t1);  // timestamp in seconds since epoch
      if (DISPLAY_MSG_TO_CONSOLE) {
        cout << "****** BROADCASTING BEACON (" << hostname;
        cout << " " << hostip << "), at " << ctime(&t1) << "****** WITH MSG: " << echoString
             << "\n\n";
      }
      // Send the string to the server
      ptrcast->udpSock->sendTo(echoString.c_str(), echoStringLen, servAddress,
                               (unsigned short)UDP_PORT);
      echoString = "BEACON|" + (string)hostip;
      sleep(5 + (rand() % 15));  // Take a rest 5-20 secs.
    }
    // Destructor closes the socket
  } catch (SocketException &e) {
    cerr << e.what() << " UDP Broadcast Thread" << endl;
    exit(1);
  }
  return NULL;
}
/***************************************************************
* Function: sendTCP
* send tcp message to one specific robot or to all robots
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots,me,etc)
*   string msg (message to be sent)
*   int which (which robot to send msg to.
*   default is 9999, or to all)
* Returns: nothing
***************************************************************/
void sendTCP(ROBOTSMAP_DATA *robotsAndMap, string msg, int which) {
  string baseString = "Q|" + (string)hostip + "|";  // base str to send
  int baseStringLen;                                // Length of str to echo
  unsigned int numOfRobots = (*robotsAndMap->robots).size();
  // first, check to see if any robots are known
  if (numOfRobots == 0) {
    cout << "No robots known. Msg not sent." << endl;
    return;
  }
  baseString.append(msg);
  baseString.append(1, '\0');
  baseStringLen = strlen(baseString.c_str());  // length of str
  try {
    if (which == 9999)  // send message to all robots known
    {
      // open a tcp socket with each robot in turn, send msg
      for (unsigned int curr = 0; curr < numOfRobots; curr++) {
        if (DISPLAY_MSG_TO_CONSOLE)
          cout << "...contacting " << (*robotsAndMap->robots).at(curr).ip << "...";
        TCPSocket sock((*robotsAndMap->robots).at(curr).ip, TCP_PORT);
        if (DISPLAY_MSG_TO_CONSOLE) cout << "OK\n" << endl;
        // Send the message
        if (DISPLAY_MSG_TO_CONSOLE)
          cout << "...sending message to " << (*robotsAndMap->robots).at(curr).ip << "...";
        sock.send(baseString.c_str(), baseStringLen);
        if (DISPLAY_MSG_TO_CONSOLE) cout << "OK\n" << endl;
      }     // end for
    } else  // send message to specified robot
    {
      // open a tcp socket with robot specified
      if (DISPLAY_MSG_TO_CONSOLE)
        cout << "...contacting " << (*robotsAndMap->robots).at(which).ip << "..";
      TCPSocket sock((*robotsAndMap->robots).at(which).ip, TCP_PORT);
      if (DISPLAY_MSG_TO_CONSOLE) cout << "OK\n" << endl;
      // Send the message
      if (DISPLAY_MSG_TO_CONSOLE)
        cout << "...sending message to " << (*robotsAndMap->robots).at(which).ip << "...";
      sock.send(baseString.c_str(), baseStringLen);
      if (DISPLAY_MSG_TO_CONSOLE) cout << "OK\n" << endl;
    }
  } catch (SocketException &e) { cerr << e.what() << endl; }
}
/***************************************************************
* Function: sendUDP
* send udp message to all robots
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots,me,etc)
*   string msg (message to be sent)
* Returns: nothing
***************************************************************/
void sendUDP(ROBOTSMAP_DATA *robotsAndMap, string msg) {
  string baseString = "Q|" + (string)hostip + "|";  // base str to send
  int baseStringLen;                                // Length of str to echo
  unsigned int numOfRobots = (*robotsAndMap->robots).size();
  // first, check to see if any robots are known
  if (numOfRobots == 0) {
    cout << "No robots known. Msg not sent." << endl;
    return;
  }
  baseString.append(msg);
  baseString.append(1, '\0');
  baseStringLen = strlen(baseString.c_str());  // length of str
  try {
    robotsAndMap->udpSock->sendTo(baseString.c_str(), baseStringLen, BROADCAST_ADD,
                                  (unsigned short)UDP_PORT);
  } catch (SocketException &e) { cerr << e.what() << endl; }
}
/***************************************************************
* Function: _initializeHostVars
* retrieve the host information (ip, name, etc...)
* Receives: ROBOT *me (ptr to this robot's info)
* Returns: nothing
***************************************************************/
void _initializeHostVars(ROBOT *me) {
  int retv;
  struct addrinfo hints, *ai = NULL, *aitop = NULL;
  int error, i;
  char ntop[NI_MAXHOST], strport[NI_MAXSERV];
  char udp_port[10];
  sprintf(udp_port, "%d", UDP_PORT);
  /**************************************
* get host name and address
**************************************/
  retv = gethostname((char *)hostname, 199);
  /****************************************/
  /* modified following code by David Reid
http://www.beclan.org/code_view.php?id=19 */
  memset(&hints, 0, sizeof(hints));
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  if ((error = getaddrinfo(hostname, udp_port, &hints, &aitop)) != 0) {
    printf(": %.100s: %s", hostname, gai_strerror(error));
    exit(-1);
  }
  for (ai = aitop, i = 1; ai; ai = ai->ai_next) {
    struct sockaddr_in *sa = (struct sockaddr_in *)ai->ai_addr;
    if (ai->ai_family != AF_INET && ai->ai_family != AF_INET6) { continue; }
    retv = strlen(inet_ntoa(sa->sin_addr));
    strncpy(hostip, inet_ntoa(sa->sin_addr), retv);
    hostip[retv] = '\0'; /* force str termination */
    LOCATION tempLoc = {9999, 9999, false, false, hostip};
    (*me).ip = hostip;
    (*me).name = hostname;
    (*me).direction = "u";
    (*me).location = tempLoc;
    if (getnameinfo(ai->ai_addr, ai->ai_addrlen, ntop, sizeof(ntop), strport, sizeof(strport),
                    NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
      printf("failed\n");
      continue;
    }
  }
}
/***************************************************************
* Function: _displayNetInfo
* displays the current network information
* Receives: nothing
* Returns: nothing
***************************************************************/
void _displayNetInfo() {
  cout << "\n\n\n\n\n"
       << "__________________________________________________\n"
       << "|              Network Information               |\n"
       << "|================================================|\n"
       << endl;
  cout << " Ready to broadcast and receive packets." << endl;
  cout << "    Running on Host Name: " << hostname << endl;
  cout << "    With Address: " << hostip << endl;
  cout << " Broadcasting UDP on Port: " << BROADCAST_ADD << endl;
  cout << "    UDP On Port: " << UDP_PORT << endl;
  cout << "    TCP On Port: " << TCP_PORT << endl << endl;
}
/***************************************************************
* Function: buildMap
* builds/rebuilds an rowXcol map of specified size, altering
* the 2d vector map sent to it by reference
* Receives: vector< vector<LOCATION> >*map (the 2d map)
*   int rows,cols (size of map specified)
* Returns: nothing
***************************************************************/
void buildMap(vector<vector<LOCATION> > *map, int rows, int cols) {
  if (DISPLAY_MSG_DEBUG) { cout << "\n\nCreating the map size " << rows << " x " << cols << endl; }
  // reset map back to 0-0
  for (unsigned int i = 0; i < (*map).size(); i++) ((*map).at(i)).clear();
  (*map).erase((*map).begin(), (*map).end());
  // resize the map to new specified size
  (*map).resize(rows, vector<LOCATION>(cols));
  if (DISPLAY_MSG_DEBUG) {
    cout << "\nmap size " << (*map).size() << endl;
    for (unsigned int i = 0; i < (*map).size(); i++)
      cout << " elment size " << ((*map).at(i)).size() << endl;
  }
}
/***************************************************************
* Function: addRobot
* adds a new robot to the robots vector
* Receives: vector<string> *tokens (the tokens of msg)
*   vector<ROBOT> *robots (the robots)
* Returns: nothing
***************************************************************/
void addRobot(vector<string> *tokens, vector<ROBOT> *robots) {
  ROBOT tempRobot;
  LOCATION tempLoc = {9999, 9999, false, false, (*tokens)[1]};
  tempRobot.ip = (*tokens)[1];
  tempRobot.name = "unknown";
  tempRobot.direction = "u";
  tempRobot.location = tempLoc;
  // add robot to vector list
  (*robots).push_back(tempRobot);
}
/***************************************************************
* Function: vectorRowSum
* sum adds the values of the vector it is passed, ignoring
* the column sent it.
* -modified from example of Fred Swartz (fredosaurus.com)
* Receives: const vector<float>& x (vector to sum)
*   int ignoreCol (the column to ignore)
* Returns: nothing
***************************************************************/
float vectorRowSum(const vector<float> &x, int ignoreCol) {
  float total = 0.0;  // the sum is accumulated here
  for (unsigned int i = 0; i < x.size(); i++) {
    if (i != (unsigned int)ignoreCol) total += x[i];
  }
  return total;
}
/***************************************************************
* Function: vectorColSum
* sum adds the values in the column of the vector it is passed,
* ignoring the row sent it.
* -modified from example of Fred Swartz (fredosaurus.com)
* Receives: vector< vector<float> >&prefMatrix (vector used)
*   int ignoreRow (the row to ignore)
*   int col (column to sum)
* Returns: nothing
***************************************************************/
float vectorColSum(const vector<vector<float> > &pMat, int ignoreRow, int col) {
  float total = 0.0;  // the sum is accumulated here
  for (unsigned int i = 0; i < pMat.size(); i++) {
    if (i != (unsigned int)ignoreRow) total += pMat.at(i).at(col);
  }
  return total;
}
/***************************************************************
* Function: HandleControlMsg
* handles the messages from both TCP and UDP from CONTROL
* Receives: vector<string> tokens (message sent)
*   ROBOTSMAP_DATA *robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void HandleControlMsg(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap) {
  LOCATION tempTarget;  // used in adding new targets
  int numOfTargets;     // used in adding new targets
  //##### MAP ##########################
  if (tokens[2] == "MAP")  // control is sending a map
  {
    if (DISPLAY_MSG_TO_CONSOLE)
      cout << "Received new map: " << tokens[3] << "x" << tokens[4] << endl;
    // resize map to new size here
    buildMap(robotsAndMap->map,     // map
             strToInt(tokens[3]),   // rows
             strToInt(tokens[4]));  // cols
  }
  //##### LOC ##########################
  else if (tokens[2] == "LOC")  // control is sending this robot's location
  {
    if (DISPLAY_MSG_TO_CONSOLE)
      cout << "Received MY location: " << tokens[3] << "x" << tokens[4] << "(" << tokens[5] << ")"
           << endl;
    (*robotsAndMap->me).location.row = strToInt(tokens[3]);
    (*robotsAndMap->me).location.col = strToInt(tokens[4]);
    (*robotsAndMap->me).direction = tokens[5];
  }
  //##### TAR ##########################
  else if (tokens[2] == "TAR")  // control is sending list of targets
  {
    if (DISPLAY_MSG_TO_CONSOLE) cout << "Received new targets" << endl;
    numOfTargets = strToInt(tokens[3]);
    if (numOfTargets > 0) {
      // begin by clearing all targets
      //(*robotsAndMap->targets).erase((*robotsAndMap->targets).begin(),
      //   (*robotsAndMap->targets).end());
      (*robotsAndMap->targets).clear();
      for (int current = 0; current < numOfTargets; current++) {
        tempTarget.row = strToInt(tokens[(2 * current) + 4]);
        tempTarget.col = strToInt(tokens[(2 * current) + 5]);
        tempTarget.occupied = true;
        tempTarget.target = true;
        tempTarget.ip = "";
        // add target to vector list
        (*robotsAndMap->targets).push_back(tempTarget);
      }
      if (DISPLAY_MSG_DEBUG) {
        cout << "Targets Received ( " << (*robotsAndMap->targets).size() << ")" << endl;
        for (unsigned int i = 0; i < (*robotsAndMap->targets).size(); i++) {
          cout << "[" << i << "] " << (*robotsAndMap->targets).at(i).row << "|"
               << (*robotsAndMap->targets).at(i).col << endl;
        }
      }
    }  // end if numOfTargets
  }    // end if TAR
  //##### QUIT #########################
  else if (tokens[2] == "QUIT") {
    if (DISPLAY_MSG_TO_CONSOLE) cout << "Quit command from CONTROL. Exiting program." << endl;
    exit(1);
  }
  //##### BEGIN ########################
  else if (tokens[2] == "BEGIN") {
    if (DISPLAY_MSG_TO_CONSOLE) cout << "Begin command from CONTROL. beginning" << endl;
    begin = true;
  }
  //##### STOP #########################
  else if (tokens[2] == "STOP") {
    if (DISPLAY_MSG_TO_CONSOLE) cout << "Stop command from CONTROL.stopping." << endl;
    begin = false;
  }
}
/***************************************************************
* Function: HandleRobotMsg
* handles the messages from both TCP and UDP from robots
* Receives: vector<string> tokens (message sent)
*   ROBOTSMAP_DATA *robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void HandleRobotMsg(vector<string> tokens, ROBOTSMAP_DATA *robotsAndMap, unsigned int which) {
  /*
*   REFERENCE:
*   Q - All TCP queries from a robot begin with Q| to signify a Query
*   (or answer) is being recvd directly from another robot.
*   (direct)
*   queries/information requested:
*   WHERE - ask specific robot where it is located
*   WHAT - ask specific robot for its task/target preferences
*   answers/information recvd
*   LOC - provides location of robot sending this cmd
*   PREF - provides task/target preferences of
*   robot sending this cmd
*/
  unsigned int curr;  // used in debugging
  vector<ROBOT> *robs = robotsAndMap->robots;
  int numOfPrefs;
  float distance;    // used in adding to prefs vector
  stringstream msg;  // used in answer to WHERE, WHAT
  //##### LOC ##########################
  if (tokens[2] == "LOC" && tokens.size() >= 6)  // robot sent its location
  {
    // via beacon or directly
    if (DISPLAY_MSG_TO_CONSOLE) {
      cout << "Received location from robot [" << which << "]"
           << "(" << tokens[1] << ") " << tokens[3] << "-" << tokens[4] << "(" << tokens[5] << ")"
           << endl;
    }
    // change the msg-sending robot's location information
    if (tokens.size() >= 6) {
      (*robs).at(which).location.row = strToInt(tokens[3]);
      (*robs).at(which).location.col = strToInt(tokens[4]);
      (*robs).at(which).direction = tokens[5];
    }
    if (DISPLAY_MSG_DEBUG) {
      cout << "\nCurrent known robots' locations:\n";
      for (curr = 0; curr < (*robs).size(); curr++) {
        cout << "[" << curr << "](" << (*robs).at(curr).ip
             << ") ROW: " << (*robs).at(curr).location.row
             << " COL: " << (*robs).at(curr).location.col
             << " (facing: " << (*robs).at(curr).direction << ")\n";
      }  // end for
    }    // end if debug
  }      // end else if LOC
  //##### PREF ##########################
  else if (tokens[2] == "PREF")  // robot sent its task/target preferences
  {
    numOfPrefs = strToInt(tokens[3]);
    if (numOfPrefs > 0) {
      // begin by clearing prefs
      (*robs).at(which).prefs.erase(((*robs).at(which).prefs).begin(),
                                    ((*robs).at(which).prefs).end());
      for (int current = 0; current < numOfPrefs; current++) {
        // add pref
        distance = strToFloat(tokens[(2 * current) + 4]);
        (*robs).at(which).prefs.push_back(make_pair(distance, tokens[(2 * current) + 5]));
      }
    }
  }  // end else if PREF
  //##### WHERE ##########################
  else if (tokens[2] == "WHERE")  // robot is seeking this robot's LOC
  {
    if (robotsAndMap->me->location.row != 9999)  // not default
    {
      msg.str("");  // ensure the stringstream is clear at start
      msg << "LOC|" << robotsAndMap->me->location.row << "|" << robotsAndMap->me->location.col
          << "|" << robotsAndMap->me->direction;
      sendTCP(robotsAndMap, msg.str(), which);
    }
  }  // end else if WHERE
  //##### WHAT ##########################
  else if (tokens[2] == "WHAT")  // robot is seeking this robot's PREF
  {
    numOfPrefs = (*robotsAndMap->me).prefs.size();
    // first, check to see if preferences have been set
    if (numOfPrefs == 0) {
      if (DISPLAY_MSG_DEBUG) cout << "Preferences not set, so preferences not sent." << endl;
    } else {
      msg.str("");  // ensure the stringstream is clear at start
      msg << "PREF|" << numOfPrefs;
      for (int curr = 0; curr < numOfPrefs;
           curr++) {  // sorted order ascending by float component of the pair
        msg << "|" << (*robotsAndMap->me).prefs.at(curr).first << "|"
            << (*robotsAndMap->me).prefs.at(curr).second;
      }
      sendTCP(robotsAndMap, msg.str(), which);
    }
  }  // end else if WHAT
}
/***************************************************************
* Function: DetermineOwnPrefs
* determines preferences for each known target,
* currently based solely on distance.
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots and map)
* Returns: nothing
***************************************************************/
void DetermineOwnPrefs(ROBOTSMAP_DATA *robotsAndMap) {
  int myrow = (*robotsAndMap->me).location.row, mycol = (*robotsAndMap->me).location.col;
  float distance, max;   // distance and max distance
  unsigned int curr;     // used in debugging sorted prefs
  stringstream keystr;   // used for key-x of pair in vector myPrefs
  list<float> distList;  // used for max distance
  int numOfTargets = (*robotsAndMap->targets).size();
  (*robotsAndMap->me).prefs.clear();  // clear out the current prefs
  if (numOfTargets > 0 && myrow != 9999) {
    if (DISPLAY_MSG_TO_CONSOLE) { cout << "\nCalculating my preferences..."; }
    //calculate distance between robot and each target
    for (int current = 0; current < numOfTargets; current++) {
      distance = sqrt((pow((float)myrow - (*robotsAndMap->targets).at(current).row, 2)) +
                      (pow((float)mycol - (*robotsAndMap->targets).at(current).col, 2)));
      distList.push_back(distance);
      keystr.str("");
      keystr << "t" << current;
      // make_pair creates a pair<float,string> object and add to vector
      (*robotsAndMap->me).prefs.push_back(make_pair(distance, keystr.str()));
    }
    distList.sort();
    max = distList.back();  // grab the largest distance value
    // linear transformation to Euclidean distance
    for (curr = 0; curr < (*robotsAndMap->me).prefs.size(); curr++) {
      (*robotsAndMap->me).prefs.at(curr).first =
          1 - ((*robotsAndMap->me).prefs.at(curr).first / max);
    }
    if (DISPLAY_MSG_TO_CONSOLE) { cout << "DONE.\n"; }
    if (DISPLAY_MSG_DEBUG) {
      for (curr = 0; curr < (*robotsAndMap->me).prefs.size();
           curr++) {  // order of how they were added
        cout << (*robotsAndMap->me).prefs.at(curr).second << "="
             << (*robotsAndMap->me).prefs.at(curr).first << endl;
      }
    }
  }  // end if numOfTargets
}
/***************************************************************
* Function: ComputeOwnCoupledSelectionPrefs
* compute new preference vector for me based upon
* the prefMatrix sent it. sends this to all known robots
* (via TCP). The last robot in the prefMatrix is me (this
* robot).
* Receives: vector< vector<float> >*prefMatrix (robotsXtargets)
*   ROBOTSMAP_DATA *robotsAndMap (ptrs to robots, etc)
* Returns: true (if converged), false (if not)
***************************************************************/
bool ComputeOwnCoupledSelectionPrefs(vector<vector<float> > *prefMatrix,
                                     ROBOTSMAP_DATA *robotsAndMap) {
  int row = (*prefMatrix).size() - 1;           // this robot's row in the matrix
  int prefSize = (*prefMatrix).at(row).size();  //(*robotsAndMap->me).prefs.size();
  bool isConverged = false;
  // vars used in coupled selection equation
  float kappa = 1;  // time scaling parameter
  float curVal;
  // current value at row x col
  float B = 1;
  float B2 = 1;
  // Beta coefficient represents the coupling strength
  // Peter Molnar suggests 0 < B < .5, though paper states B>.5
  float addedVal;
  // Peter Molnar states that kappa is linked to the motion
  // equation (force model), and is meaningless if one just considers
  // the decision process. If Kappa is very small the decision process
  // is slowed down with respect to the movement of the robots, (or in
  // general, without robots moving).
  for (int j = 0; j < prefSize; j++) {
    curVal = (*prefMatrix).at(row).at(j);
    if (curVal == 1) {
      isConverged = true;
      continue;
    }                         // it converged
    else if (curVal == 0) {}  // it converged zero
    addedVal = kappa * curVal *
               (1 - ((pow(curVal, 2)) - (B * (pow(vectorColSum(*prefMatrix, row, j), 2))) -
                     (B2 * (pow(vectorRowSum((*prefMatrix).at(row), j), 2)))));
    //   curVal += kappa * curVal *
    //   (1 - (pow(curVal,2))
    //   - (B * (pow(vectorColSum(*prefMatrix, row, j),2)))
    //   - (B2 * (pow(vectorRowSum((*prefMatrix).at(row), j),2))) );
    curVal = curVal + addedVal;
    // rounding correction for float value comparisions
    if (curVal <= 0.00001)
      curVal = 0;
    else if (curVal >= .99999)
      curVal = 1;
    // update prefMatrix and this robot's prefs
    (*prefMatrix).at(row).at(j) = curVal;
    (*robotsAndMap->me).prefs[j].first = curVal;
  }  // end for
  SendOwnPrefs(robotsAndMap);
  return isConverged;
}
/***************************************************************
* Function: SendOwnPrefs
* sends this robot's task/target preferences (via TCP) to
* all known robots
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots,me,etc)
* Returns: nothing
***************************************************************/
void SendOwnPrefs(ROBOTSMAP_DATA *robotsAndMap) {
  int numOfRobots = (*robotsAndMap->robots).size();
  int prefSize = (*robotsAndMap->me).prefs.size();
  stringstream msg;  // used in creating the message
  // first, check to see if preferences have been set
  if (prefSize == 0) {
    if (DISPLAY_MSG_DEBUG) cout << "Preferences not set, so preferences not sent." << endl;
    return;
  }
  // second, check to see if any robots are known
  if (numOfRobots == 0) {
    if (DISPLAY_MSG_DEBUG) cout << "No robots known. Preferences not sent." << endl;
    return;
  }
  msg.str("");  // ensure the stringstream is clear at start
  msg << "PREF|" << prefSize;
  for (int curr = 0; curr < prefSize;
       curr++) {  // sorted order ascending by float component of the pair
    msg << "|" << (*robotsAndMap->me).prefs.at(curr).first << "|"
        << (*robotsAndMap->me).prefs.at(curr).second;
  }
  if (DISPLAY_MSG_DEBUG) cout << "\nSending preferences to all known robots..." << endl;
  sendTCP(robotsAndMap, msg.str());
}
/***************************************************************
* Function: CheckRobotsLocs
* checks each robot to see if its location is known.(row/col
* ==9999 means unknown loc). If unknown, send a request for
* that robot's location (via TCP)
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptr to robots, etc)
* Returns: true (if all locs are known), false (>=1 unknown)
***************************************************************/
bool CheckRobotsLocs(ROBOTSMAP_DATA *robotsAndMap) {
  int numOfRobots = (*robotsAndMap->robots).size();
  stringstream msg;
  // used in creating the message
  bool allLocsKnown = true;  // return value
  for (int curr = 0; curr < numOfRobots; curr++) {
    if ((*robotsAndMap->robots).at(curr).location.row == 9999)  // unkn loc
    {
      allLocsKnown = false;
      msg.str("");  // ensure the stringstream is clear at start
      msg << "WHERE";
      sendTCP(robotsAndMap, msg.str(), curr);  // request loc
    }
  }  // end for
  return allLocsKnown;
}
/***************************************************************
* Function: CheckRobotsPrefs
* checks each robot to see if its task/target preference
* is known. If unknown, send a request for that robot's
* preferences (via TCP)
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptr to robots, etc)
* Returns: true (if all prefs are known), false (>=1 unknown)
***************************************************************/
bool CheckRobotsPrefs(ROBOTSMAP_DATA *robotsAndMap) {
  int numOfRobots = (*robotsAndMap->robots).size();
  int prefSize;  // used for each robot
  stringstream msg;
  // used in creating the message
  bool allPrefsKnown = true;  // return value
  for (int curr = 0; curr < numOfRobots; curr++) {
    prefSize = (*robotsAndMap->robots).at(curr).prefs.size();
    //if (prefSize == 0 && ((1+(rand()%25))%2)) // prefs are not known
    if (prefSize == 0)  // prefs are not known
    {
      allPrefsKnown = false;
      msg.str("");  // ensure the stringstream is clear at start
      msg << "WHAT";
      sendTCP(robotsAndMap, msg.str(), curr);  // request pref
    }
  }  // end for
  return allPrefsKnown;
}
/***************************************************************
* Function: TaskDecision
* decide/determine which robot to which task/target.
* implementation of my algorithm to pair robots to
* targets based upon everyone's preferences.
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptr to robots, etc)
* Returns: nothing
***************************************************************/
void TaskDecision(ROBOTSMAP_DATA *robotsAndMap) {
  //ROBOTSMAP_DATA robotsDataCopy = *robotsAndMap; // copy
  //vector<ROBOT> *robs = robotsDataCopy.robots; // short form ptr
  //vector<LOCATION> *tars = robotsDataCopy.targets; // short form ptr
  vector<ROBOT> *robs = robotsAndMap->robots;      // short form ptr
  vector<LOCATION> *tars = robotsAndMap->targets;  // short form ptr
  vector<vector<float> > prefMatrix;
  // the preference matrix
  int numOfRobots = (*robs).size();   // number of robots known
  int numOfTargets = (*tars).size();  // number of targets
  // find # of ones to consider matrix converged
  int needed = ((numOfRobots + 1) - numOfTargets <= 0) ? (numOfRobots + 1) : numOfTargets;
  int decided = 0;  // count of how many are decided
  unsigned int iterations = 0;
  // used in debugging
  unsigned int myPrefSize = 0, targetToDo = 9999;
  // RESET prefMatrix by erasing and resizing with current data
  for (unsigned int i = 0; i < prefMatrix.size(); i++) prefMatrix.at(i).clear();
  prefMatrix.erase(prefMatrix.begin(), prefMatrix.end());
  prefMatrix.resize(numOfRobots + 1, vector<float>(numOfTargets));
  // create one-to-one correspondence of robots to tasks
  while (decided != needed && begin) {
    decided = 0;  // reset number of ones seen
    // FILL prefMatrix
    //FillPrefMatrix(robotsDataCopy, prefMatrix);
    FillPrefMatrix(*robotsAndMap, prefMatrix);
    // check here: if numOfTargets==1 and there are no other known robots,
    // then assign that target location to this robot. Don't converge.
    if (numOfRobots == 0 && numOfTargets == 1) {
      prefMatrix.at(0).at(0) = 1;
      break;  // leave the while loop
    }
    // DISPLAY current preference matrix
    if (DISPLAY_MSG_DEBUG) {
      cout << "Iteration #" << ++iterations << endl;
      DisplayPrefMatrix(&prefMatrix);
    }
    // COMPUTE own coupled selection pref vector
    if (ComputeOwnCoupledSelectionPrefs(&prefMatrix, robotsAndMap)) {
      decided++;
    }  // this robot's prefs converged, so increment
    // DETERMINE # of other robots' pref vectors converged at this point
    decided += DetermineConvergedNumber(&prefMatrix, false);
    // ERASE all the known robot's preference, except self.
    ResetAllRobotsPrefs(robotsAndMap);
    // show decided vs needed
    if (DISPLAY_MSG_DEBUG) { cout << "needed:" << needed << " decided:" << decided << endl; }
    // WAIT for new preferences from other known robots
    while (begin && !CheckRobotsPrefs(robotsAndMap)) { sleep(1); }
  }  // end while loop
  // DISPLAY final preference matrix
  if (DISPLAY_MSG_DEBUG) {
    cout << "Iteration Final" << endl;
    DisplayPrefMatrix(&prefMatrix);
  }
  // find the target that this robot needs to do
  myPrefSize = prefMatrix.at(numOfRobots).size();
  for (unsigned int curpref = 0; curpref < myPrefSize; curpref++) {
    if (prefMatrix.at(numOfRobots).at(curpref) == 1) {
      targetToDo = curpref;
      break;
    }
  }
  // if robot has a task/target to do, then move it there
  if (targetToDo != 9999)  // a task/target has been decided
  {
    //robotsAndMap ONLY to update the actual location
    //targetToDo is the task/target for this robot
    //tars is the current listing (the copy) of targets
    // and their respective locations.
    MoveRobotToTarget(robotsAndMap, targetToDo, tars);  // move to target
  }
  // ResetAllRobotsPrefs(robotsAndMap, true);
}
/***************************************************************
* Function: FillPrefMatrix
* fill the prefMatrix with preferences from known robots
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots, etc.)
*   vector< vector<float> >*prefMatrix (ptr prefMatrix)
* Returns: nothing
***************************************************************/
void FillPrefMatrix(ROBOTSMAP_DATA &robotsAndMap, vector<vector<float> > &prefMatrix) {
  vector<ROBOT> *robs = robotsAndMap.robots;  // short form
  int numOfRobots = (*robs).size() + 1;       // number of robots known + me
  int currob, curpref;
  // used in setting up matrix
  int prefSize;
  for (currob = 0; currob < numOfRobots - 1; currob++) {
    prefSize = (*robs).at(currob).prefs.size();
    for (curpref = 0; curpref < prefSize; curpref++) {  // add pref for target to prefmatrix
      prefMatrix.at(currob).at(curpref) = (*robs).at(currob).prefs[curpref].first;
    }
  }
  // add me to the preference matrix at [numOfRobots]
  prefSize = robotsAndMap.me->prefs.size();
  for (curpref = 0; curpref < prefSize; curpref++) {  // add pref for target to prefmatrix
    prefMatrix.at(numOfRobots - 1).at(curpref) = robotsAndMap.me->prefs[curpref].first;
  }
}
/***************************************************************
* Function: DisplayPrefMatrix
* displays a row x col graph of each robot's preferences
* as existing in the prefMatrix sent to it. typically
* used for debugging
* Receives: vector< vector<float> >*prefMatrix (ptr prefMatrix)
* Returns: nothing
***************************************************************/
void DisplayPrefMatrix(vector<vector<float> > *prefMatrix) {
  int nRob = (*prefMatrix).size();        // number of robots/rows
  int nTar = (*prefMatrix).at(0).size();  // number of targets/cols
  stringstream strkey;
  // used in debugging
  cout << " ";
  for (int j = 0; j < nTar; j++) { cout << setfill(' ') << setw(11) << j; }
  cout << endl;
  cout << " ";
  cout << setfill('-') << setw(nTar * 12);
  cout << "-" << endl;  // draws a line of proportional size
  for (int i = 0; i < nRob; i++) {
    cout << setfill(' ') << setw(3) << i;
    for (int j = 0; j < nTar; j++) {
      strkey.str("");
      strkey << setw(11) << (*prefMatrix).at(i).at(j);
      cout << "|" << strkey.str();
    }
    cout << "|\n ";
    cout << setfill('-') << setw((nTar * 12) + 1);
    cout << "-" << endl;  // draws a line of proportional size
  }
}
/***************************************************************
* Function: ResetAllRobotsPrefs
* erases all robots' prefs, returning their vector size to 0x0
* Receives: ROBOTSMAP_DATA *robotsAndMap (ptrs to robots, etc).
*   bool includeSelf (whether to include this robot,
*   default is false)
* Returns: nothing
***************************************************************/
void ResetAllRobotsPrefs(ROBOTSMAP_DATA *robotsAndMap, bool includeSelf) {
  for (unsigned int curr = 0; curr < (*robotsAndMap->robots).size(); curr++) {
    (*robotsAndMap->robots)
        .at(curr)
        .prefs.erase((*robotsAndMap->robots).at(curr).prefs.begin(),
                     (*robotsAndMap->robots).at(curr).prefs.end());
  }
  if (includeSelf) {
    // erase me's pref
    (*robotsAndMap->me)
        .prefs.erase((*robotsAndMap->me).prefs.begin(), (*robotsAndMap->me).prefs.end());
  }
}
/***************************************************************
* Function: DetermineConvergedNumber
* determines how many rows in the prefMatrix have converged.
* it skips the last row, which is this robot's prefs, if
* var self is false (default is true...to include self)
* Receives: vector< vector<float> >*prefMatrix (ptr prefMatrix)
*   bool self (whether to include self, default true)
* Returns: # of robots converged in the prefMatrix
***************************************************************/
int DetermineConvergedNumber(vector<vector<float> > *prefMatrix, bool self) {
  int ones = 0;                           // return value
  float curVal;                           // current value at rowXcol
  int nRob = (*prefMatrix).size();        // number of robots/rows
  int nTar = (*prefMatrix).at(0).size();  // number of targets/cols
  int rows = (self) ? nRob : nRob - 1;
  for (int i = 0; i < rows; i++) {
    for (int j = 0; j < nTar; j++) {
      curVal = (*prefMatrix).at(i).at(j);
      if (curVal == 1) {
        ones++;
        continue;
      }  // it converged
    }
  }  // end for
  return ones;
}
// used to hook into robot, from Acroname example for garciaApp
class acpGarciaAppExecute : public acpCallback {
 public:
  acpGarciaAppExecute(acpGarcia *pcGarcia, acpObject *pBehavior)
      : m_pcGarcia(pcGarcia), m_pBehavior(pBehavior) {}
  aErr call();

 private:
  acpGarcia *m_pcGarcia;
  acpObject *m_pBehavior;
};
aErr acpGarciaAppExecute::call() {
  cout << "behavior \"" << m_pBehavior->getNamedValue("name")->getStringVal() << "\" with id "
       << m_pBehavior->getNamedValue("unique-id")->getIntVal() << " executing...\n";
  return aErrNone;
} /* sExecute callback*/
class acpGarciaAppComplete : public acpCallback {
 public:
  acpGarciaAppComplete(acpGarcia *pcGarcia, acpObject *pBehavior)
      : m_pcGarcia(pcGarcia), m_pBehavior(pBehavior) {}
  aErr call();

 private:
  acpGarcia *m_pcGarcia;
  acpObject *m_pBehavior;
};
/* * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * */
aErr acpGarciaAppComplete::call() {
  cout << "completed with status = "
       << m_pBehavior->getNamedValue("completion-status")->getIntVal();
  return aErrNone;
} /* sComplete callback*/
/***************************************************************
* Function: MoveRobotToTarget
* instantiate and move this robot to the task/target location
* specified. (Altered heavily from the triangle demo application
* of the Garcia API examples)
* Receives: ROBOTSMAP_DATA *robotsAndMap (only to update this
*   robot's actual location)
*   unsigned int toDo (the task/target for this robot)
*   vector<LOCATION> *tars (current listing (the copy)
*   of knwon targets)
* Returns: nothing
***************************************************************/
void MoveRobotToTarget(ROBOTSMAP_DATA *robotsAndMap, unsigned int toDo, vector<LOCATION> *tars) {
  vector<pair<string, float> > moveQ;  // list of commands to do
  float rotAngle45 = 3.14159265 / 4;
  float rotAngle90 = 3.14159265 / 2;
  float rotAngle180 = 3.14159265;
  float lastAngle = 0;  // used in queuing
  LOCATION myTarget;    // location of task/target
  myTarget.row = (*tars).at(toDo).row;
  myTarget.col = (*tars).at(toDo).col;
  int myrow = (*robotsAndMap->me).location.row, mycol = (*robotsAndMap->me).location.col;
  int moveQSize;  // used in enqueuing into behavior queue
  float dist;     // distance to move
  aErr err;
  aIOLib ioRef;
  acpGarcia garcia;
  acpObject *pBehavior;
  aIO_GetLibRef(&ioRef, &err);
  cout << "waiting for garcia\n";
  while (!garcia.getNamedValue("active")->getBoolVal()) {
    cout << "still waiting\n";
    aIO_MSSleep(ioRef, 100, NULL);
  }
  // future work:
  // flush the queue
  //garcia.flushQueuedBehaviors(); // stop previous behavior queue, if any
  // set direction (internally and externally) facing north, after
  // flushing queue
  // determine how to get there, and place in a vector moveQ
  // #### IN THE SAME ROW #################
  if (myrow == myTarget.row)  // in same row
  {
    if (mycol <= myTarget.col) {
      moveQ.push_back(make_pair("pivot", -rotAngle90));
      dist = (myTarget.col - mycol) * squareSize;
      moveQ.push_back(make_pair("move", dist));
      moveQ.push_back(make_pair("pivot", rotAngle90));  // face north
    } else if (mycol > myTarget.col) {
      moveQ.push_back(make_pair("pivot", rotAngle90));
      dist = (mycol - myTarget.col) * squareSize;
      moveQ.push_back(make_pair("move", dist));
      moveQ.push_back(make_pair("pivot", -rotAngle90));  // face north
    }
  }
  // #### IN THE SAME COL #################
  else if (mycol == myTarget.col)  // in same col
  {
    if (myrow <= myTarget.row)  // turn around, move to target
    {
      moveQ.push_back(make_pair("pivot", rotAngle180));
      dist = (myTarget.row - myrow) * squareSize;
      moveQ.push_back(make_pair("move", dist));
      moveQ.push_back(make_pair("pivot", -rotAngle180));  // face north
    } else if (myrow > myTarget.row)                      // move forward to target
    {
      dist = (myrow - myTarget.row) * squareSize;
      moveQ.push_back(make_pair("move", dist));
    }
  }
  // #### NOT SAME ROW OR COL #################
  else  // target's row != myrow && target's col != mycol
  {
    // first, move diagonally to the closest we can get
    if (myrow < myTarget.row)  // turn around, move to target
    {
      moveQ.push_back(make_pair("pivot", rotAngle180));
      // we're going to move diagonally
      if (myTarget.col < mycol) {
        moveQ.push_back(make_pair("pivot", -rotAngle45));
        lastAngle = -rotAngle45;
      } else {
        moveQ.push_back(make_pair("pivot", rotAngle45));
        lastAngle = rotAngle45;
      }
      // enqueue how far to go diagonally
      while (myTarget.col != mycol && myTarget.row != myrow) {
        dist = diagDist;  // one square diagonally
        moveQ.push_back(make_pair("move", dist));
        if (myTarget.col < mycol) {
          mycol--;
        } else {
          mycol++;
        }
      }                           // end while
      lastAngle = lastAngle * 3;  // used in returning to start state
    }                             // end if
    else                          // myrow > myTarget.row
    {
      // we're going to move diagonally
      if (myTarget.col < mycol) {
        moveQ.push_back(make_pair("pivot", rotAngle45));
        lastAngle = -rotAngle45;  // pivot rev dir afterwards
      } else {
        moveQ.push_back(make_pair("pivot", -rotAngle45));
        lastAngle = rotAngle45;  // pivot rev dir afterwards
      }
      // enqueue how far to go diagonally
      while (myTarget.col != mycol && myTarget.row != myrow) {
        dist = diagDist;  // one square diagonally
        moveQ.push_back(make_pair("move", dist));
        if (myTarget.col < mycol) {
          mycol--;
        } else {
          mycol++;
        }
      }  // end while
    }
    // check if we have arrived at myTarget via diagonal moving
    if (myTarget.col == mycol && myTarget.row == myrow)  // we're there
    {
      moveQ.push_back(make_pair("pivot", lastAngle));  // face north
    } else  // not there, but in same row or col as target
    {
      // #### IN THE SAME ROW, NOW #################
      if (myrow == myTarget.row)  // in same row
      {
        if (mycol <= myTarget.col) {
          moveQ.push_back(make_pair("pivot", -rotAngle90));
          dist = (myTarget.col - mycol) * squareSize;
          moveQ.push_back(make_pair("move", dist));
          moveQ.push_back(make_pair("pivot", rotAngle90));  // face n
        } else if (mycol > myTarget.col) {
          moveQ.push_back(make_pair("pivot", rotAngle90));
          dist = (mycol - myTarget.col) * squareSize;
          moveQ.push_back(make_pair("move", dist));
          moveQ.push_back(make_pair("pivot", -rotAngle90));  // face n
        }
      }
      // #### IN THE SAME COL, NOW #################
      else if (mycol == myTarget.col)  // in same col
      {
        if (myrow <= myTarget.row)  // turn around, move to target
        {
          moveQ.push_back(make_pair("pivot", rotAngle180));
          dist = (myTarget.row - myrow) * squareSize;
          moveQ.push_back(make_pair("move", dist));
          moveQ.push_back(make_pair("pivot", -rotAngle180));  // face n
        } else if (myrow > myTarget.row)                      // move forward to target
        {
          dist = (myrow - myTarget.row) * squareSize;
          moveQ.push_back(make_pair("move", dist));
        }
      }  // end else
    }    // end else
  }      // end else NOT SAME ROW OR COL
  // ####### QUEUE THE BEHAVIORS INTO ROBOT #######
  moveQSize = moveQ.size();  // how many commands/actions
  acpValue executeCB;
  acpValue completeCB;
  acpValue lengthVal;
  acpValue rotationVal;
  // go through vector moveQ and process each (string,float) pair
  for (int curr = 0; curr < moveQSize; curr++) {
    // ##### MOVE #####################
    if (moveQ.at(curr).first == "move") {
      lengthVal = moveQ.at(curr).second;
      pBehavior = garcia.createNamedBehavior("move", "makeitso");
      pBehavior->setNamedValue("distance", &lengthVal);
      executeCB.set(new acpGarciaAppExecute(&garcia, pBehavior));
      pBehavior->setNamedValue("execute-callback", &executeCB);
      completeCB.set(new acpGarciaAppComplete(&garcia, pBehavior));
      pBehavior->setNamedValue("completion-callback", &completeCB);
      garcia.queueBehavior(pBehavior);
    }
    // ##### PIVOT ####################
    else if (moveQ.at(curr).first == "pivot") {
      rotationVal = moveQ.at(curr).second;
      pBehavior = garcia.createNamedBehavior("pivot", "boldlygo");
      pBehavior->setNamedValue("angle", &rotationVal);
      executeCB.set(new acpGarciaAppExecute(&garcia, pBehavior));
      pBehavior->setNamedValue("execute-callback", &executeCB);
      completeCB.set(new acpGarciaAppComplete(&garcia, pBehavior));
      pBehavior->setNamedValue("completion-callback", &completeCB);
      garcia.queueBehavior(pBehavior);
    }
    // ##### OTHER CMDS ###############
    else  // other commands, if needed
    {}
  }  // end for
  //acpValue lengthVal(0.5f);
  //acpValue rotationVal((float)(3.14159265 / 4)); // 45 degrees
  // this loop checks to see when the list above is complete
  // and checks for callbacks in 100 mSec intervals
  while (!garcia.getNamedValue("idle")->getBoolVal()) garcia.handleCallbacks(100);
  cout << "done\n";
  // update robot with new location
  (*robotsAndMap->me).location.row = myrow;
  (*robotsAndMap->me).location.col = mycol;
  aIO_ReleaseLibRef(ioRef, &err);
}
