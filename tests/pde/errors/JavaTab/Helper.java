// ERROR: a .java tab
public class Helper {}
