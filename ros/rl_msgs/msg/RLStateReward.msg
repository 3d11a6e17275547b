float32[] state
float32 reward
bool terminal
