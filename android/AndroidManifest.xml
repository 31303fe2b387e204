<?xml version="1.0" encoding="utf-8"?>
<!-- The mobiface talking head on Android: the same core as the desktop emulator, hosted by one
     Activity with a GLSurfaceView. minSdk 26 is the API level the core's classes are checked
     against (animal-sniffer); OpenGL ES 1.1 is the paper's path, ES 2.0 is used when the device
     profile asks for it. -->
<manifest xmlns:android="http://schemas.android.com/apk/res/android"
    package="org.mobiface.android"
    android:versionCode="1"
    android:versionName="0.1.0">

    <uses-sdk android:minSdkVersion="26" android:targetSdkVersion="29" />

    <uses-feature android:glEsVersion="0x00010001" android:required="true" />

    <application
        android:label="mobiface"
        android:allowBackup="false">
        <activity
            android:name=".TalkingHeadActivity"
            android:label="mobiface"
            android:exported="true"
            android:configChanges="orientation|screenSize|keyboardHidden"
            android:windowSoftInputMode="adjustResize">
            <intent-filter>
                <action android:name="android.intent.action.MAIN" />
                <category android:name="android.intent.category.LAUNCHER" />
            </intent-filter>
        </activity>
    </application>
</manifest>
