#!/usr/bin/env bash
# An embedder's view of the library: installs it, makes a fresh Maven project that depends on nothing else, copies
# the README's "Embedding" examples into it as they stand, and checks what that project gets:
#   - the dependency tree has JOGL's and GlueGen's natives for Windows x64, macOS, Linux x64 and aarch64, and no
#     charting, statistics, test or benchmark artifact;
#   - the library jar holds no tiger.cli, tiger.bench or examples class;
#   - both examples compile, and the headless one renders a PNG (on EGL with no display).
# Prints one line per check and exits 1 if any fails. Usage: bench/embedding-check.sh [WORK_DIR]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WORK="${1:-$(mktemp -d)}"
VERSION="$(mvn -B -q -Dstyle.color=never -f "$ROOT/pom.xml" help:evaluate -Dexpression=project.version -DforceStdout | tr -d "\033" | sed "s/\[[0-9;]*m//g")"
failures=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; failures=$((failures + 1)); fi; }

echo "embedding-check: installing the library $VERSION" >&2
mvn -B -q -f "$ROOT/pom.xml" install -DskipTests >&2
JAR="$HOME/.m2/repository/org/tigerdvr/tiger-dvr/$VERSION/tiger-dvr-$VERSION.jar"

mkdir -p "$WORK/src/main/java"
cat > "$WORK/pom.xml" <<EOF
<project xmlns="http://maven.apache.org/POM/4.0.0">
  <modelVersion>4.0.0</modelVersion>
  <groupId>example</groupId>
  <artifactId>embedder</artifactId>
  <version>1</version>
  <build><plugins><plugin>
    <groupId>org.apache.maven.plugins</groupId><artifactId>maven-compiler-plugin</artifactId><version>3.13.0</version>
    <configuration><release>17</release></configuration>
  </plugin></plugins></build>
  <dependencies>
    <dependency><groupId>org.tigerdvr</groupId><artifactId>tiger-dvr</artifactId><version>$VERSION</version></dependency>
  </dependencies>
</project>
EOF
# every ```java block of the README's Embedding section, into a file named for its public class
awk '/^## Embedding/{on=1; next} /^## /{on=0} on' "$ROOT/README.md" | awk -v dir="$WORK/src/main/java" '
  /^```java/{code=1; text=""; next}
  /^```/{ if (code) { match(text, /public class [A-Za-z0-9_]+/); name=substr(text, RSTART+13, RLENGTH-13);
          f=dir "/" name ".java"; printf "%s", text > f; close(f) } code=0; next }
  code{text=text $0 "\n"}'

(cd "$WORK" && mvn -B -q dependency:tree -DoutputFile=tree.txt >&2)
tree="$WORK/tree.txt"
for platform in windows-amd64 macosx-universal linux-amd64 linux-aarch64; do
  check "natives-$platform for JOGL and GlueGen" \
    "[ \$(grep -c 'natives-$platform' '$tree') -ge 2 ]"
done
check "no jfreechart, commons-math3, test or benchmark artifact" \
  "! grep -Eq 'jfreechart|commons-math|junit|assertj|jazzer|archunit|pitest|:test' '$tree'"
check "the library jar has no tiger.cli, tiger.bench or examples class" \
  "! jar tf '$JAR' | grep -Eq '^tiger/(cli|bench|examples)/'"
check "the README's examples are there ($(ls "$WORK/src/main/java" | tr '\n' ' '))" \
  "[ -f '$WORK/src/main/java/HeadlessExample.java' ] && [ -f '$WORK/src/main/java/SwingExample.java' ]"
check "the README's examples compile against the library alone" "(cd '$WORK' && mvn -B -q compile >&2)"

(cd "$WORK" && mvn -B -q dependency:build-classpath -Dmdep.outputFile=cp.txt >&2)
python3 - "$WORK/sphere.nrrd" <<'EOF'
import sys
n = 32
data = bytes(1 if ((i - 15.5) ** 2 + (j - 15.5) ** 2 + (k - 15.5) ** 2) < (0.4 * n) ** 2 else 0
             for k in range(n) for j in range(n) for i in range(n))
with open(sys.argv[1], "wb") as f:
    f.write(f"NRRD0004\ntype: uint8\ndimension: 3\nsizes: {n} {n} {n}\nencoding: raw\n\n".encode() + data)
EOF
check "the headless example renders a PNG" "(cd '$WORK' && env -u DISPLAY EGL_PLATFORM=surfaceless java \
  -Dnativewindow.ws.name=.egl -Djogl.quirks.force=NoSurfacelessCtx -Djogl.disable.opengldesktop=true \
  -cp target/classes:\$(cat cp.txt) HeadlessExample sphere.nrrd mip.png >&2) && [ -s '$WORK/mip.png' ]"
echo "embedding-check: the project is in $WORK; $failures check(s) failed" >&2
[ "$failures" -eq 0 ]
