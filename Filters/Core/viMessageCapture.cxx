#include "viMessageCapture.h"

#include <vtkObject.h>

namespace vi
{

void MessageCapture::Execute(vtkObject*, unsigned long event, void* data)
{
  const std::string message = data ? static_cast<const char*>(data) : "";
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
}

void MessageCapture::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

std::string MessageCapture::Sentence(const std::string& message)
{
  std::string sentence = message;
  const std::size_t preamble = sentence.find("): ");
  if (preamble != std::string::npos)
  {
    sentence = sentence.substr(preamble + 3);
  }
  while (!sentence.empty() && (sentence.back() == '\n' || sentence.back() == ' '))
  {
    sentence.pop_back();
  }
  return sentence;
}

} // namespace vi
