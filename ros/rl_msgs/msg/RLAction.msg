int32 action
