float32[] from_state
int32 action
float32[] to_state
float32 reward
bool terminal
