#!/usr/bin/env bash
# Builds the Android app from the root build's jar and this module's classes, with D8 from Maven
# Central and Debian's aapt, zipalign and apksigner (see /work/shared/ANDROID.md-style notes in
# docs/android.md). Run by Maven (android/pom.xml), never by hand:
#   build-apk.sh resources BUILD_DIR          the resource package Robolectric reads (assets, manifest)
#   build-apk.sh apk BUILD_DIR OUT.apk        dex, package, align, sign (a debug key made here)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
mode="$1"
mkdir -p "$2"
build="$(cd "$2" && pwd)"
framework=/usr/share/android-framework-res/framework-res.apk
say() { echo "build-apk: $*" >&2; }
need() {
    command -v "$1" >/dev/null 2>&1 || { say "$1 is missing: install the Debian package $2 (.ci/packages.txt)"; exit 1; }
}
need aapt aapt
[ -f "$framework" ] || { say "$framework is missing: install android-framework-res"; exit 1; }

# The assets: every shipped level of the default head (the app picks the one the handset
# profile's budgets admit, as the desktop does) and that profile.
assets="$build/apk/assets"
rm -rf "$assets"
mkdir -p "$assets/lod" "$assets/profile"
for n in 922 552 304 193 137; do
    cp "$root/assets/lod/default-head-$n.mfm" "$assets/lod/"
done
cp "$root/emulator/nokia-n95.properties" "$assets/profile/handset.properties"

resources="$build/apk/resources.ap_"
aapt package -f -M "$here/AndroidManifest.xml" -A "$assets" -I "$framework" -F "$resources"
if [ "$mode" = resources ]; then
    # Robolectric's two AAR dependencies: their classes, for the test class path.
    for a in monitor idling; do
        if [ -f "$build/aar/$a.aar" ]; then
            mkdir -p "$build/aar/$a"
            unzip -q -o "$build/aar/$a.aar" classes.jar -d "$build/aar/$a"
        fi
    done
    exit 0
fi

out="$(cd "$(dirname "$3")" && pwd)/$(basename "$3")"
need zipalign zipalign
need apksigner apksigner
need keytool openjdk-17-jdk-headless
inputs="$build/apk-inputs"
work="$build/apk/work"
rm -rf "$work"
mkdir -p "$work/dex" "$work/bridge" "$work/javares"

# From the root jar besides the core: the FreeTTS adapter (the same speech as the desktop's) and
# the device profile format (plain properties parsing; it lives with the desktop's profiles).
bridge=(
    'org/mobiface/speech/freetts/*'
    'org/mobiface/emulator/DeviceProfile*.class'
)
(cd "$work/bridge" && unzip -q -o "$root/target/mobiface.jar" "${bridge[@]}" -x '*Benchmark*')

# classes.dex: the core, the bridge, FreeTTS, the app and its javax.sound.sampled.AudioFormat
# (D8 takes jars, not folders).
jar cf "$work/bridge.jar" -C "$work/bridge" .
jar cf "$work/app.jar" -C "$build/classes" .
jar cf "$work/substitute.jar" -C "$build/substitute-classes" .
java -cp "$inputs/r8.jar" com.android.tools.r8.D8 --release --min-api 26 \
    --lib "$inputs/android.jar" --lib "$inputs/opengl-api.jar" \
    --output "$work/dex" \
    "$root/target/mobiface-core.jar" "$work/bridge.jar" "$inputs/freetts.jar" \
    "$work/app.jar" "$work/substitute.jar" \
    >"$work/d8.log" 2>&1 || { cat "$work/d8.log" >&2; exit 1; }
# D8 reports FreeTTS's old class files (missing EnclosingMethod attributes) as info: kept in
# d8.log, not repeated here.

# Java resources at the APK's root, where the class loader finds them: the core's tables, and of
# FreeTTS's data what kevin16 reads (its diphones, the CMU lexicon and letter-to-sound rules, the
# English carts); not the 8 kHz kevin, the time-announcing voice or the cmudict04 lexicon.
# (unzip exits 1 on the FreeTTS jar's harmless header warnings.)
(cd "$work/javares" && unzip -q -o "$root/target/mobiface-core.jar" -x '*.class' 'META-INF/*')
(cd "$work/javares" && unzip -q -o "$inputs/freetts.jar" -x '*.class' 'META-INF/*' \
    '*/cmu_time_awb/*' '*/cmudict04_*' '*/cmutimelex_*' \
    '*/cmu_us_kal/cmu_us_kal.bin' '*/cmu_us_kal/cmu_us_kal.idx') || [ $? -eq 1 ]
find "$work/javares" -type d -empty -delete

unsigned="$work/unsigned.apk"
cp "$resources" "$unsigned"
(cd "$work/dex" && aapt add "$unsigned" classes*.dex >/dev/null)
(cd "$work/javares" && find . -type f | sed 's|^\./||' | sort | xargs aapt add "$unsigned" >/dev/null)
zipalign -f -p 4 "$unsigned" "$work/aligned.apk"

# A debug key made at build time, kept in the build directory only (never committed).
key="$build/debug.keystore"
if [ ! -f "$key" ]; then
    keytool -genkeypair -keystore "$key" -storepass android -keypass android -alias mobiface \
        -keyalg RSA -keysize 2048 -validity 10000 -dname "CN=mobiface debug" >/dev/null 2>&1
fi
tmp="$out.tmp"
apksigner sign --ks "$key" --ks-pass pass:android --key-pass pass:android --ks-key-alias mobiface \
    --out "$tmp" "$work/aligned.apk"
rm -f "$tmp.idsig"
mv -f "$tmp" "$out"
say "wrote $out ($(stat -c %s "$out") bytes)"
