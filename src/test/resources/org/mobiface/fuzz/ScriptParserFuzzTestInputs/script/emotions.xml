<?xml version="1.0" encoding="UTF-8"?>
<!-- Every emotion of the paper's markup, at full and at reduced intensity, with breaks and marks.
     Nesting is allowed: the innermost element wins, with its own intensity (default 1). -->
<speech>
  <mark name="start"/>
  This sentence is neutral.
  <break time="300ms"/>
  <joy>I am happy to see you.</joy>
  <joy intensity="0.4">A little happy, still.</joy>
  <break time="0.5s"/>
  <mark name="sad"/>
  <sadness>The shop is closed today.</sadness>
  <sadness intensity="0.5">Maybe it opens tomorrow.</sadness>
  <break strength="medium"/>
  <anger>Somebody took my parking space.</anger>
  <anger intensity="0.3">It happens, I suppose.</anger>
  <break strength="weak"/>
  <fear>Did you hear that noise?</fear>
  <fear intensity="0.6">It was only the wind.</fear>
  <break strength="strong"/>
  <mark name="surprise"/>
  <surprise>You came all this way!</surprise>
  <surprise intensity="0.5">I did not expect you.</surprise>
  <break strength="x-weak"/>
  <disgust>This milk has gone off.</disgust>
  <disgust intensity="0.7">Throw it away, please.</disgust>
  <break strength="x-strong"/>
  <joy intensity="0.8">
    Good news first,
    <sadness intensity="0.6">then the bad news,</sadness>
    and good news again.
    <neutral>Now back to neutral.</neutral>
  </joy>
  <break strength="none"/>
  <neutral intensity="1">That is all.</neutral>
  <mark name="end"/>
</speech>
