# ralign command
