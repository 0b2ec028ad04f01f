"""Control: the unicycle model and receding-horizon control."""
