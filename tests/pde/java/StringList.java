// StringList.java - a stand-in for Processing's StringList (processing.data), with the methods the .pde corpus
// uses; toString() in Processing's form.
import java.util.*;

public class StringList implements Iterable<String> {
  ArrayList<String> data = new ArrayList<>();
  public StringList() {}
  public int size() { return data.size(); }
  public String get(int i) { return data.get(i); }
  public void append(String s) { data.add(s); }
  public boolean hasValue(String s) { return data.contains(s); }
  public void sort() { Collections.sort(data); }
  public void reverse() { Collections.reverse(data); }
  public String[] array() { return data.toArray(new String[0]); }
  public String join(String sep) { return String.join(sep, data); }
  public String toString() {
    StringBuilder sb = new StringBuilder("StringList size=" + size() + " [ ");
    for (int i = 0; i < data.size(); i++) { if (i > 0) sb.append(", "); sb.append("\"" + data.get(i) + "\""); }
    return sb.append(" ]").toString();
  }
  public Iterator<String> iterator() { return data.iterator(); }
}
