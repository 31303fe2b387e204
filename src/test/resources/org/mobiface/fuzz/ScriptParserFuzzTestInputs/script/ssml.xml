<?xml version="1.0" encoding="UTF-8"?>
<!-- SSML-style input: a <speak> root with its usual attributes, breaks by time and strength,
     marks, and EmotionML-style <emotion> elements (happiness is the paper's joy). -->
<speak version="1.0" xmlns="http://www.w3.org/2001/10/synthesis"
       xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:schemaLocation="http://www.w3.org/2001/10/synthesis http://www.w3.org/TR/speech-synthesis/synthesis.xsd"
       xml:lang="en-US">
  <mark name="greeting"/>
  Hello, and welcome.
  <break time="500ms"/>
  <emotion category="happiness">It is good to have you here.</emotion>
  <break strength="strong"/>
  <mark name="warning"/>
  <emotion category="fear" intensity="0.6">Mind the step on your way out.</emotion>
  <break time="1s"/>
  <emotion category="surprise" intensity="0.8">Oh, you found the hidden door!</emotion>
  <emotion category="neutral">Goodbye.</emotion>
</speak>
